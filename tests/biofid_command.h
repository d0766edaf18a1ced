// Runs the biofid command as a user does, for the end-to-end tests.
#pragma once

#include <filesystem>
#include <string>

namespace biofid::testing {

struct CommandRun {
  int exit_code;       // -1 when the command did not exit normally
  std::string output;  // stdout and stderr, interleaved as a terminal shows them
};

// `biofid ARGS` through the shell (ARGS is quoted by the caller), in `dir` (the source tree, so
// that the defaults resolve as from the repository root), after `env` (e.g. "A=1 B=2").
CommandRun RunBiofid(const std::string& args,
                     const std::filesystem::path& dir = {},
                     const std::string& env = "");

}  // namespace biofid::testing
