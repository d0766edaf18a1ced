// What happens to a corridor's published curves before they are rated, for the catalog loader
// and `biofid score` alike (one path): the test's time origin moves every time history to its
// own onset, a specimen set with `construct:` becomes the band built from it (the specimens
// kept for the peak targets and the report), and an x-y band learns the part of the response
// it rates. Each step is recorded in LoadedCorridor::transformations, which the report shows.
//
//   ShiftCorridorsToOrigin(rule, {{"force", &force_corridor}, {"deflection", &disp}}, &diag);
//   ConstructBand(options, &force_corridor);
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/diagnostics.h"
#include "corridors/construction/build_corridor.h"
#include "validation/loader/catalog.h"

namespace biofid::validation {

// A corridor and the channel on its y axis.
struct CorridorOnChannel {
  std::string y;  // channel name
  LoadedCorridor* corridor = nullptr;
};

// Moves every time history of the corridors to t = 0 at the rule's onset: a specimen on the
// rule's channel at its own onset; a specimen on another channel at the onset of the specimen of
// the same name on the rule's channel (the same test, recorded on two channels); a time band by
// the onset of its mean. A corridor it cannot move (no specimen of that name, a band without a
// mean, a curve that never reaches the threshold) is a diagnostic naming it.
void ShiftCorridorsToOrigin(const TimeOriginRule& rule,
                            const std::vector<CorridorOnChannel>& corridors,
                            Diagnostics* diag);

// Replaces a specimen set by the band built from it, keeping the specimens.
void ConstructBand(const corridors::ConstructionOptions& options, LoadedCorridor* corridor);

// The x-y part a band rates ("loading", "loading_and_unloading"; empty: derived).
void SetXyPart(const std::string& part, LoadedCorridor* corridor);

}  // namespace biofid::validation
