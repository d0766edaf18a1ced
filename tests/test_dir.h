// A fresh temporary folder per test, so that two test runs on one machine (or two tests of one
// run under ctest -j) never write into each other's files.
//
//   const TestDir dir("catalog_loader");          // $TMPDIR/biofid_catalog_loader_XXXXXX
//   std::ofstream(dir.path() / "case.yaml") << text;
//
// The folder is removed when the TestDir goes out of scope, unless BIOFID_KEEP_TEST_DIRS is
// set in the environment (to look at what a failing test wrote).
//
//   fs::path out = FreshTestPath("biofid_report_cli");   // $TMPDIR/biofid_report_cli_XXXXXX/
//                                                         //   biofid_report_cli, not yet there
//
// FreshTestPath is for a test that needs a path that does not exist yet (an output folder a
// command must create); its unique parent folder is removed when the test binary exits.
#pragma once

#include <filesystem>
#include <string>

namespace biofid::testing {

class TestDir {
 public:
  explicit TestDir(const std::string& name);
  ~TestDir();
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& child) const { return path_ / child; }
  // Writes `text` to `name` below the folder (creating subfolders) and returns its path.
  std::filesystem::path Write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

// A path inside a fresh unique folder; the path itself does not exist yet.
std::filesystem::path FreshTestPath(const std::string& name);

}  // namespace biofid::testing
