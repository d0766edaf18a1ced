// The draft `biofid import` writes from a load-case folder (import_source.h): per load case a
// draft catalog entry, the experiment files it rates against with a draft provenance sidecar,
// and per model a response set of the outputs found — laid out as biofid's own tree, so that
// the folder is a catalog of its own until its parts are moved over:
//
//   OUT/catalog/<test id>.yaml                          the draft catalog entry
//   OUT/corridors/data/<study>/<file>.csv               the experiment file, byte for byte
//   OUT/corridors/data/<study>/<file>.csv.provenance.yaml  where it came from (git: repository,
//                                                        commit, path), the rest drafted
//   OUT/responses/<model>/responses.yaml                 a response set (format dynasaur) ...
//   OUT/responses/<model>/<load case>/Dynasaur_output.csv  ... and the outputs it names, copied
//
// What the folder says in machine-readable form is written as data: the curves of each
// experiment file (bands: an upper/lower pair; the rest specimens), the model outputs' objects,
// channels and units (a catalog channel per output, its quantity from the unit). What it does
// not say (citation, setup, impactor, speed, body region, the model part, the experiment
// files' units, the rating methods, the gate's threshold) is a draft field (core/draft_fields.h)
// that `biofid lint --catalog OUT/catalog --data-root OUT` reports at its file:line until it
// is filled in. Nothing is guessed: a hint (the folder's name, the file's unit) is said as a
// hint inside the draft text.
//
//   const ImportSource src = ReadImportSource("validation/Guillemot-1998-Pelvis");
//   const ImportSummary s = WriteImportDraft(src, "imported");   // replaces `imported` whole
//
// Preconditions: none on `out` beyond being writable; it is replaced as one unit
// (core/atomic_file.h AtomicFolder), so a failed import leaves it as it was.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "validation/importer/import_source.h"

namespace biofid::validation {

struct ImportSummary {
  std::vector<std::string> tests;          // the draft entries' ids
  std::vector<std::string> data_files;     // relative to `out`
  std::vector<std::string> response_sets;  // relative to `out`, one per model
  int draft_fields = 0;                    // how many the user has to fill in
};

// A catalog test id for a load case of a study: lower case, [a-z0-9_.-].
std::string ImportedTestId(const std::string& study, const std::string& load_case);

ImportSummary WriteImportDraft(const ImportSource& source, const std::filesystem::path& out);

}  // namespace biofid::validation
