#include "core/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "core/diagnostics.h"
#include "tests/test_dir.h"

namespace biofid {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

fs::path FreshDir(const std::string& name) {
  const auto dir = biofid::testing::FreshTestPath("biofid_atomic_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

size_t Entries(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST_CASE("atomic writes replace the file whole and leave no temporary behind") {
  const auto dir = FreshDir("replace");
  const auto file = dir / "sub" / "results.json";
  WriteFileAtomically(file, "first");
  WriteFileAtomically(file, "second");
  CHECK(ReadFile(file) == "second");
  CHECK(Entries(dir / "sub") == 1);
}

TEST_CASE("an unwritable output is bad input naming the path and the system's reason") {
  const auto dir = FreshDir("unwritable");
  std::ofstream(dir / "plain") << "a regular file";
  const fs::path below = dir / "plain" / "out" / "results.json";
  CHECK_THROWS_AS(WriteFileAtomically(below, "x"), InputError);
  CHECK_THROWS_WITH(WriteFileAtomically(below, "x"),
                    Contains((dir / "plain").string()) && Contains("Not a directory"));
  CHECK_THROWS_WITH(CheckWritable(below), Contains("Not a directory"));
  CHECK_THROWS_WITH(CheckWritableFolder(dir / "plain"), Contains("it is a file"));
  // a folder where the file should be
  fs::create_directories(dir / "taken");
  CHECK_THROWS_WITH(WriteFileAtomically(dir / "taken", "x"), Contains("it is a folder"));
  CHECK_THROWS_WITH(CheckWritable(dir / "taken"), Contains("it is a folder"));
  CHECK(fs::is_directory(dir / "taken"));
}

TEST_CASE("checking that an output can be written leaves nothing behind") {
  const auto dir = FreshDir("probe");
  CheckWritable(dir / "a" / "b" / "results.json");
  CheckWritableFolder(dir / "c" / "d");
  CHECK(Entries(dir) == 0);  // the folders made for the probe are gone again
  std::ofstream(dir / "kept") << "old";
  CheckWritable(dir / "kept");
  CHECK(ReadFile(dir / "kept") == "old");
  CHECK(Entries(dir) == 1);
}

TEST_CASE("a write that runs out of space fails with the reason and keeps the old file") {
  // RLIMIT_FSIZE makes write(2) fail part-way (EFBIG), as a full disk does (ENOSPC); in a child,
  // so that the limit does not reach the other tests
  const auto dir = FreshDir("full");
  const fs::path file = dir / "results.json";
  WriteFileAtomically(file, "old");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{.rlim_cur = 1000, .rlim_max = RLIM_INFINITY};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      WriteFileAtomically(file, std::string(100000, 'x'));
    } catch (const InputError& e) {
      const std::string what = e.what();
      _exit(what.find(file.string()) != std::string::npos &&
                    what.find("File too large") != std::string::npos
                ? 0
                : 2);
    } catch (...) {
      _exit(3);
    }
    _exit(1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(ReadFile(file) == "old");
  CHECK(Entries(dir) == 1);  // no temporary left
}

TEST_CASE("reading a folder, a missing file or an empty file") {
  const auto dir = FreshDir("read");
  CHECK_THROWS_WITH(ReadFile(dir), Contains("is a folder"));
  CHECK_THROWS_WITH(ReadFile(dir / "missing"), Contains("No such file or directory"));
  std::ofstream(dir / "empty").flush();
  CHECK(ReadFile(dir / "empty").empty());
}

TEST_CASE("a folder replaced as one unit: the new content whole, or the old one untouched") {
  const auto dir = FreshDir("folder");
  const fs::path target = dir / "report";
  {
    AtomicFolder first(target);
    WriteFileAtomically(first.staging() / "index.html", "one");
    WriteFileAtomically(first.staging() / "plots" / "a.svg", "a");
    CHECK_FALSE(fs::exists(target));  // nothing shows before the commit
    first.Commit();
  }
  CHECK(ReadFile(target / "index.html") == "one");
  {
    AtomicFolder failed(target);
    WriteFileAtomically(failed.staging() / "index.html", "half");
    // destroyed without Commit: an error on the way
  }
  CHECK(ReadFile(target / "index.html") == "one");
  CHECK(fs::exists(target / "plots" / "a.svg"));
  CHECK(Entries(dir) == 1);  // no staging folder left
  {
    AtomicFolder second(target);
    WriteFileAtomically(second.staging() / "index.html", "two");
    second.Commit();
  }
  CHECK(ReadFile(target / "index.html") == "two");
  CHECK_FALSE(fs::exists(target / "plots"));  // the old content went with the old folder
  CHECK(Entries(dir) == 1);
  std::ofstream(dir / "file") << "x";
  CHECK_THROWS_WITH(AtomicFolder(dir / "file"), Contains("a file of that name is in the way"));
}

}  // namespace
}  // namespace biofid
