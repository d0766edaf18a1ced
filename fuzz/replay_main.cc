// Replays inputs through the harnesses without libFuzzer, in any build:
//   fuzz_replay HARNESS FILE_OR_FOLDER...                  exit 0 when every input was handled
//   fuzz_replay HARNESS SEEDS... --raw fuzz/regressions/HARNESS  every path after --raw as is
//   fuzz_replay --write-corpus DIR HARNESS FILE_OR_FOLDER...  writes them as a seed corpus
//   fuzz_replay --show-refusals HARNESS ...            prints why each refused input was refused
// A folder stands for every file below it (README.md files aside); a shipped file becomes the
// harness's input through its seed maker (fuzz/harness.h); a path after --raw (what the fuzzer
// saved: already the harness's input) is taken byte for byte, and may not exist yet. A finding
// aborts (or trips a sanitizer) as it did under the fuzzer.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz/harness.h"

namespace {
namespace fs = std::filesystem;

struct Input {
  fs::path file;
  bool raw = false;  // the harness's input as it is (after --raw), not a shipped file to convert
};

// The files named, folders expanded; false when a path does not exist.
bool CollectInputs(const std::vector<std::string>& args, std::vector<Input>* inputs) {
  bool raw = false;
  for (const fs::path p : args) {
    if (p == "--raw") {
      raw = true;
      continue;
    }
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        if (e.is_regular_file() && e.path().filename() != "README.md")
          inputs->push_back({e.path(), raw});
      }
    } else if (fs::is_regular_file(p)) {
      inputs->push_back({p, raw});
    } else if (raw) {
      continue;  // a harness's regression folder exists once a fuzzer has found something
    } else {
      std::fprintf(stderr, "fuzz_replay: %s: no such file or folder\n", p.c_str());
      return false;
    }
  }
  return true;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  fs::path corpus;
  if (!args.empty() && args[0] == "--show-refusals") {
    biofid::fuzz::ShowRefusals() = true;
    args.erase(args.begin());
  }
  if (args.size() >= 2 && args[0] == "--write-corpus") {
    corpus = args[1];
    args.erase(args.begin(), args.begin() + 2);
  }
  if (args.empty()) {
    std::fprintf(stderr,
                 "usage: fuzz_replay [--show-refusals] [--write-corpus DIR] HARNESS "
                 "FILE_OR_FOLDER... [--raw FILE_OR_FOLDER...]\n"
                 "harnesses: %s\n",
                 biofid::fuzz::HarnessNames().c_str());
    return 2;
  }
  const std::string name = args[0];
  const biofid::fuzz::Harness harness = biofid::fuzz::FindHarness(name);
  if (harness == nullptr) {
    std::fprintf(stderr,
                 "fuzz_replay: no harness '%s' (harnesses: %s)\n",
                 name.c_str(),
                 biofid::fuzz::HarnessNames().c_str());
    return 2;
  }
  std::vector<Input> inputs;
  if (!CollectInputs({args.begin() + 1, args.end()}, &inputs)) return 2;
  if (!corpus.empty()) fs::create_directories(corpus);
  size_t used = 0;
  for (const Input& p : inputs) {
    const std::optional<std::string> data = p.raw ? biofid::fuzz::FileBytes(p.file)
                                                  : biofid::fuzz::InputFrom(name, p.file);
    if (!data) continue;
    ++used;
    if (!corpus.empty()) {
      std::ofstream(corpus / ("seed-" + std::to_string(used)), std::ios::binary) << *data;
      continue;
    }
    harness(reinterpret_cast<const uint8_t*>(data->data()), data->size());
  }
  if (!corpus.empty()) {
    std::printf("%s: wrote %zu inputs\n", name.c_str(), used);
  } else {
    std::printf("%s: replayed %zu inputs, %ld refused as bad input\n",
                name.c_str(),
                used,
                biofid::fuzz::RefusedInputs());
  }
  return 0;
}
