// The rating window of a test's channel: the time a response must cover for its ratings to
// rate all of what the catalog asks for.
//
// A channel's windows are
//  - the test's evaluation interval (`processing.interval`), where it has one, for every channel
//    a corridor or injury criterion uses;
//  - for every rating of a time-history corridor (a time band, or specimen time histories) on
//    the channel, the time span the rating samples: where the band's lower, upper (and mean)
//    curves, or all the specimens, are defined (validation/ratings/band_reference.h), from the
//    test's time zero at the earliest. Ratings of
//    a peak (`peak`) and x-y corridors have none: a peak is a value, a cross-plot has no time;
//    a cross-plot's response must instead run past the part its band rates (CheckCrossPlots).
// A response covers a window when it starts no later than the window's start and ends no
// earlier than its end, within one of its own sample intervals (the ratings' tolerance). The
// built-in solver is not held to it (its responses warn in the rating instead): a file that
// ends early is an FE run that stopped, whose score would silently rate only part of the test.
//
//   for (const RatingWindow& w : RatingWindows(test, "impactor_force")) ...
//   if (std::string why = CheckCoverage(signal, windows); !why.empty()) -> errored
#pragma once

#include <string>
#include <vector>

#include "core/signal.h"
#include "validation/loader/catalog.h"

namespace biofid::validation {

struct RatingWindow {
  double start = 0, end = 0;  // s
  std::string what;           // e.g. "the time band 'pmhs_force_time' (iso18571 rating)"
};

std::vector<RatingWindow> RatingWindows(const LoadedTestCase& test, const std::string& channel);

// Empty when `s` covers every window; else why not, naming the window and both spans in ms.
std::string CheckCoverage(const Signal& s, const std::vector<RatingWindow>& windows);

// A cross-plot has no time window; what a response must cover there is the part the x-y band
// rates (validation/ratings/xy_path.h, CutOffRatedPart): its loading, or its unloading. One
// entry per rated x-y corridor whose part the response's channels (by name) cut off, naming
// the channel whose end cuts it (x for a loading corridor, y for one that covers unloading).
struct CutOffCrossPlot {
  std::string channel;
  std::string why;  // names the corridor
};
std::vector<CutOffCrossPlot> CheckCrossPlots(const LoadedTestCase& test,
                                             const std::vector<Signal>& channels);

}  // namespace biofid::validation
