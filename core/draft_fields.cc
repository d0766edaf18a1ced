#include "core/draft_fields.h"

#include <fmt/format.h>

#include "core/yaml_locator.h"

namespace biofid {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

void Scan(const YAML::Node& node,
          const std::string& path,
          const std::string& file,
          Diagnostics* diag,
          int* found) {
  if (node.IsScalar()) {
    if (!IsDraftValue(node.Scalar())) return;
    ++*found;
    const std::string what(Trim(std::string_view(node.Scalar()).substr(kDraftMarker.size())));
    diag->Add(DiagnosticAt(file,
                           node.Mark(),
                           path.empty() ? "<document>" : path,
                           node.Scalar(),
                           "is a draft field: `biofid import` could not fill it in from the "
                           "folder it read",
                           what.empty() ? "fill it in" : "fill it in: " + what));
    return;
  }
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      Scan(node[i], fmt::format("{}[{}]", path, i), file, diag, found);
    }
    return;
  }
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      Scan(it->second, path.empty() ? key : path + "." + key, file, diag, found);
    }
  }
}

}  // namespace

bool IsDraftValue(std::string_view scalar) {
  return Trim(scalar).substr(0, kDraftMarker.size()) == kDraftMarker;
}

std::string DraftValue(std::string_view what) { return fmt::format("{} {}", kDraftMarker, what); }

int AddDraftFields(const YAML::Node& root, const std::string& file, Diagnostics* diag) {
  int found = 0;
  if (root.IsDefined()) Scan(root, "", file, diag, &found);
  return found;
}

}  // namespace biofid
