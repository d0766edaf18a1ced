#include "fuzz/harness.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>

#include "core/source_tree.h"

namespace biofid::fuzz {

std::filesystem::path ScratchDir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() /
                   ("biofid_fuzz_" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::filesystem::path ScratchFile(const std::string& name, std::string_view text) {
  const auto path = ScratchDir() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(text.data(), text.size());
  return path;
}

std::filesystem::path Source() { return SourceDir(); }

long& RefusedInputs() {
  static long refused = 0;
  return refused;
}

bool& ShowRefusals() {
  static bool show = false;
  return show;
}

void Refused(const InputError& e) {
  ++RefusedInputs();
  if (ShowRefusals()) std::fprintf(stderr, "refused: %s\n", e.what());
}

namespace {
std::map<std::string, Harness>& Registry() {
  static std::map<std::string, Harness> registry;
  return registry;
}
std::map<std::string, SeedMaker>& SeedMakers() {
  static std::map<std::string, SeedMaker> makers;
  return makers;
}
}  // namespace

RegisterHarness::RegisterHarness(const char* name, Harness harness) { Registry()[name] = harness; }

Harness FindHarness(const std::string& name) {
  const auto it = Registry().find(name);
  return it == Registry().end() ? nullptr : it->second;
}

RegisterSeedMaker::RegisterSeedMaker(const char* name, SeedMaker maker) {
  SeedMakers()[name] = maker;
}

std::optional<std::string> InputFrom(const std::string& name, const std::filesystem::path& file) {
  const auto it = SeedMakers().find(name);
  if (it != SeedMakers().end()) return it->second(file);
  return FileBytes(file);
}

std::string FileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string HarnessNames() {
  std::string out;
  for (const auto& [name, _] : Registry()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace biofid::fuzz
