// Where a file sits in a git checkout, for the provenance of imported data: the repository
// (owner/name of its `origin` remote on GitHub or GitLab), the commit checked out and the
// file's path in the repository. Read from the .git folder's files (HEAD, refs, packed-refs,
// config), without running git; a worktree's or submodule's ".git" file is followed to its
// folder (and its commondir).
//
//   std::optional<GitLocation> at = LocateInGit("checkout/validation/Guillemot-1998-Pelvis/x.csv");
//   if (at) provenance.source = {.repository = at->repository, .commit = at->commit, ...};
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace biofid::validation {

struct GitLocation {
  std::string repository;  // "owner/name"; empty when the remote is not a known host
  std::string commit;      // 40 hex digits; empty when HEAD cannot be resolved
  std::string path;        // the file's path relative to the checkout's root
};

// Nothing when `file` is not inside a git checkout.
std::optional<GitLocation> LocateInGit(const std::filesystem::path& file);

}  // namespace biofid::validation
