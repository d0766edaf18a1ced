// Builds one test's responses from a response set's recipes: reads the files through the
// readers (each file once per test), converts time and values to SI, projects, combines,
// applies sign, scale and time offset, and checks the result against the rating window.
//
//   Responses r = BuildResponses(set, test);   // kNotRun, kErrored (with every reason), kOk
//
// Units. A file that states its units (ISO-MME, CSV headers, Dynasaur) is read in them; a
// unit the recipe declares must then agree (a file in kN declared as N is an error, not a
// conversion). A file that states none (LS-DYNA, OpenRadioss) takes the declared unit, else
// the set's unit system for the channel's quantity; neither is an error. A unit of another
// quantity than the catalog channel's is an error; a file that calls a length "dimensionless"
// (Dynasaur writes displacements so) counts as stating none, with a warning.
//
// Combining. Terms on different time grids are combined on the first term's samples where
// all are defined (linear interpolation of the others); terms that share no time are an
// error.
//
// Errors (the test is errored, the others go on): a file missing, unreadable or cut short (a
// run that stopped, a copy cut short), an entity or component it lacks, a unit that disagrees
// or does not fit, a response shorter than the rating window. Each reason names the mapping
// (responses.yaml:line:column and its key), the file and the line in it.
#pragma once

#include "validation/loader/catalog.h"
#include "validation/responses/response_set.h"
#include "validation/runner/response_source.h"

namespace biofid::validation {

// Why one channel could not be had (the test is then errored).
struct ChannelProblem {
  std::string channel;
  const ChannelRecipe* recipe = nullptr;
  std::string message;  // the file and line in it, the rule broken
};

// `problems`, when given, receives one entry per channel that could not be had.
Responses BuildResponses(const ResponseSet& set,
                         const LoadedTestCase& test,
                         std::vector<ChannelProblem>* problems = nullptr);

}  // namespace biofid::validation
