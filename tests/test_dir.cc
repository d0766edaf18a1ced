#include "tests/test_dir.h"

#include <stdlib.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace biofid::testing {
namespace {

std::filesystem::path MakeUniqueFolder(const std::string& stem) {
  const std::string pattern =
      (std::filesystem::temp_directory_path() / (stem + "_XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) {
    throw std::runtime_error("cannot create a temporary folder from " + pattern);
  }
  return buffer.data();
}

void RemoveUnlessKept(const std::filesystem::path& path) {
  if (std::getenv("BIOFID_KEEP_TEST_DIRS") != nullptr) return;
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

// The parents of the FreshTestPath()s, removed when the test binary exits.
struct ExitCleanup {
  std::vector<std::filesystem::path> folders;
  ~ExitCleanup() {
    for (const auto& f : folders) RemoveUnlessKept(f);
  }
};

}  // namespace

TestDir::TestDir(const std::string& name) : path_(MakeUniqueFolder("biofid_" + name)) {}

TestDir::~TestDir() { RemoveUnlessKept(path_); }

std::filesystem::path FreshTestPath(const std::string& name) {
  static ExitCleanup cleanup;
  const std::filesystem::path parent = MakeUniqueFolder(name);
  cleanup.folders.push_back(parent);
  return parent / name;
}

std::filesystem::path TestDir::Write(const std::string& name, const std::string& text) const {
  const std::filesystem::path file = path_ / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

}  // namespace biofid::testing
