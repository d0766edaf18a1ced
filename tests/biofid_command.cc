#include "tests/biofid_command.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>

#include <catch2/catch.hpp>

#include "core/source_tree.h"

namespace biofid::testing {

CommandRun RunBiofid(const std::string& args,
                     const std::filesystem::path& dir,
                     const std::string& env) {
  const std::string where = dir.empty() ? SourceDir().string() : dir.string();
  const std::string command =
      "cd '" + where + "' && " + env + " '" BIOFID_EXE "' " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  std::array<char, 4096> buffer{};
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace biofid::testing
