// The libFuzzer harnesses of biofid's readers of outside input (scripts/fuzz).
//
// Each harness feeds one input to one reader. Bad input is expected and must come back as an
// InputError (with its diagnostics); anything else — a crash, a sanitizer finding, another
// exception escaping, a hang — is a finding. Linked with libfuzzer_main.cc, one harness is a
// libFuzzer target (scripts/fuzz); linked all together with replay_main.cc, they are a plain
// program that replays saved inputs, which the tests run on every committed regression input
// (fuzz/regressions/<harness>/) and on seeds from the shipped files, in every build.
//
//   BIOFID_FUZZ_HARNESS(csv) { ParseCsv(text, "input.csv", {}); }
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/diagnostics.h"

namespace biofid::fuzz {

// This process's scratch folder, and a file in it holding `text` (for readers that take a path).
std::filesystem::path ScratchDir();
std::filesystem::path ScratchFile(const std::string& name, std::string_view text);

// The source tree (the shipped body model and catalog the harnesses load once).
std::filesystem::path Source();

using Harness = int (*)(const uint8_t* data, size_t size);
// Registers a harness by name (the replay program and the libFuzzer entry point find it).
struct RegisterHarness {
  RegisterHarness(const char* name, Harness harness);
};
// How many inputs came back as bad input (an InputError), for the replay program's summary;
// with ShowRefusals() set, each refusal's message goes to stderr.
long& RefusedInputs();
bool& ShowRefusals();
void Refused(const ::biofid::InputError& e);

// The harnesses linked into this program, by name.
Harness FindHarness(const std::string& name);
std::string HarnessNames();

// For a harness whose input is not one shipped file as it is (a data file with its sidecar):
// turns a shipped file into the harness's input, or nullopt for a file that is not its kind.
using SeedMaker = std::optional<std::string> (*)(const std::filesystem::path& file);
struct RegisterSeedMaker {
  RegisterSeedMaker(const char* name, SeedMaker maker);
};
// The input `file` gives the harness `name`: the seed maker's, else the file's bytes.
std::optional<std::string> InputFrom(const std::string& name, const std::filesystem::path& file);
// A file's bytes (a saved finding is already a harness's input).
std::string FileBytes(const std::filesystem::path& file);

}  // namespace biofid::fuzz

// Defines the harness body `void FuzzOne_<name>(std::string_view text)` and registers it; an
// InputError is the expected outcome of bad input, anything else escapes to the fuzzer.
#define BIOFID_FUZZ_HARNESS(name)                                                  \
  static void FuzzOne_##name(std::string_view text);                               \
  static int Fuzz_##name(const uint8_t* data, size_t size) {                       \
    try {                                                                          \
      FuzzOne_##name(std::string_view(reinterpret_cast<const char*>(data), size)); \
    } catch (const ::biofid::InputError& e) {                                      \
      ::biofid::fuzz::Refused(e);                                                  \
    }                                                                              \
    return 0;                                                                      \
  }                                                                                \
  static const ::biofid::fuzz::RegisterHarness kRegister_##name(#name, Fuzz_##name); \
  static void FuzzOne_##name(std::string_view text)
