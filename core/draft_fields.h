// Draft fields: values a tool could not fill in and left for the user, marked so that they can
// never be mistaken for data.
//
// `biofid import` turns a folder of a public validation repository into a draft catalog entry,
// its corridor data sidecars and a response set. Whatever the folder does not say in
// machine-readable form (the impactor, the speed, the citation, the units of a column) is
// written as a string that starts with "DRAFT:" and says what to fill in:
//
//   speed: "DRAFT: impact speed, e.g. 4.3 m/s (not in the folder's files)"
//
// Every loader of such a document (the catalog, corridor data sidecars, response sets) scans it
// for draft fields first and reports each one at its file:line:column, so that `biofid lint`
// lists them until the user has filled them in; no draft value is ever read as a value.
//
//   Diagnostics diag;
//   AddDraftFields(root, "case.yaml", &diag);   // one diagnostic per draft field
//   if (!diag.empty()) return;                  // the rest of the document is not checked yet
#pragma once

#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "core/diagnostics.h"

namespace biofid {

// The marker a draft value starts with.
inline constexpr std::string_view kDraftMarker = "DRAFT:";

// Whether a scalar is a draft value.
bool IsDraftValue(std::string_view scalar);

// "DRAFT: " followed by what the user must fill in.
std::string DraftValue(std::string_view what);

// Adds one diagnostic per draft value in the document (at its key path and place); returns how
// many it found.
int AddDraftFields(const YAML::Node& root, const std::string& file, Diagnostics* diag);

}  // namespace biofid
