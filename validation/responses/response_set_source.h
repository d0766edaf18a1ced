// ResponseSetSource: another model's outputs, given as a response set, as a ResponseSource —
// `biofid rate` scores them through the same runner, processing, ratings, injury criteria,
// results file, history and gate as `biofid run` scores biofid's own solver.
//
//   const ResponseSet set = LoadResponseSet("theirs/responses", catalog);   // InputError
//   const ResponseSetSource source(set);
//   RunOutcome out = Runner(catalog).Run(options, source);
//
// A test the set does not cover is not run (CaseStatus::kNotRun); a covered test whose
// responses cannot be had is errored with the reasons (response_builder.h); the others go on.
#pragma once

#include "validation/responses/response_set.h"
#include "validation/runner/response_source.h"

namespace biofid::validation {

class ResponseSetSource final : public ResponseSource {
 public:
  explicit ResponseSetSource(const ResponseSet& set) : set_(set) {}
  const ModelIdentity& model() const override { return set_.model; }
  Responses Get(const LoadedTestCase& test) const override;

 private:
  const ResponseSet& set_;
};

}  // namespace biofid::validation
