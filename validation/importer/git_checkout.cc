#include "validation/importer/git_checkout.h"

#include <fstream>
#include <regex>
#include <sstream>

namespace biofid::validation {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

bool IsSha(const std::string& s) {
  return s.size() == 40 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// The commit a ref names: a loose ref file, else a line of packed-refs.
std::string Resolve(const fs::path& git, const std::string& ref) {
  std::error_code ec;
  if (fs::exists(git / ref, ec)) return Trim(ReadText(git / ref));
  std::istringstream packed(ReadText(git / "packed-refs"));
  std::string line;
  while (std::getline(packed, line)) {
    if (line.size() > 41 && line.compare(41, std::string::npos, ref) == 0)
      return line.substr(0, 40);
  }
  return "";
}

// owner/name of the origin remote's URL on a known host.
std::string Repository(const fs::path& git) {
  std::istringstream config(ReadText(git / "config"));
  std::string line;
  bool origin = false;
  static const std::regex kUrl(
      R"(^\s*url\s*=\s*(?:https?://|ssh://)?(?:[^@/]+@)?(?:github\.com|gitlab\.com)[:/]([^/\s]+)/([^/\s]+?)(?:\.git)?/?\s*$)");
  while (std::getline(config, line)) {
    if (!line.empty() && line.front() == '[') {
      origin = line.find("[remote \"origin\"]") == 0;
      continue;
    }
    std::smatch m;
    if (origin && std::regex_match(line, m, kUrl)) return m[1].str() + "/" + m[2].str();
  }
  return "";
}

}  // namespace

std::optional<GitLocation> LocateInGit(const fs::path& file) {
  std::error_code ec;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(file), ec);
  for (fs::path dir = absolute.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    fs::path git = dir / ".git";
    fs::path common = git;  // refs and config; another folder for a worktree
    if (fs::is_regular_file(git, ec)) {
      // a worktree or submodule: ".git" is a file "gitdir: <folder>", whose commondir names
      // the repository's own folder
      const std::string line = Trim(ReadText(git));
      if (line.rfind("gitdir: ", 0) != 0) return std::nullopt;
      git = fs::path(line.substr(8));
      if (git.is_relative()) git = dir / git;
      common = git;
      const std::string commondir = Trim(ReadText(git / "commondir"));
      if (!commondir.empty()) {
        common = fs::path(commondir).is_relative() ? git / commondir : fs::path(commondir);
      }
    }
    if (fs::is_directory(git, ec)) {
      GitLocation at;
      at.path = absolute.lexically_relative(dir).generic_string();
      const std::string head = Trim(ReadText(git / "HEAD"));
      at.commit = head.rfind("ref: ", 0) == 0 ? Resolve(common, head.substr(5)) : head;
      if (!IsSha(at.commit)) at.commit.clear();
      at.repository = Repository(common);
      return at;
    }
    if (dir == dir.root_path()) break;
  }
  return std::nullopt;
}

}  // namespace biofid::validation
