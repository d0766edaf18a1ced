// The processing chain a test case asks for, applied to one output channel, with every step
// recorded for the report: the SAE J211 CFC filter (validation/processing/cfc_filter.h), linear
// resampling onto the rating grid, then the evaluation window.
//
// The resampling and the window are linear in the values, and are written once for any scalar
// (ResampleAndWindow<T>): `biofid run` applies them to double responses, calibration to Jet
// responses (calibration/differentiable_processing.h), so both rate exactly the same signal.
// The CFC filter runs on double only; calibration refuses tests that ask for it.
//
//   ProcessingLog log;
//   Signal f = ProcessChannel(raw, test.processing, &log);
#pragma once

#include <vector>

#include "core/signal.h"
#include "solver/scalar.h"
#include "validation/loader/test_case.h"
#include "validation/processing/processing_log.h"

namespace biofid::validation {

template <class T>
struct ProcessedSignal {
  std::vector<double> time;  // s
  std::vector<T> value;      // SI
  size_t size() const { return time.size(); }
};

// Resampling onto t_k = t_0 + k dt (k while t_k <= t_end + 1e-9 dt; end values held), then the
// window [start, end] (within the time-grid slack, core/time_grid.h); steps appended to `log` when
// it is not null.
template <class T>
ProcessedSignal<T> ResampleAndWindow(ProcessedSignal<T> s,
                                     const Processing& spec,
                                     ProcessingLog* log);

extern template ProcessedSignal<double> ResampleAndWindow<double>(ProcessedSignal<double>,
                                                                  const Processing&,
                                                                  ProcessingLog*);
extern template ProcessedSignal<solver::Jet> ResampleAndWindow<solver::Jet>(
    ProcessedSignal<solver::Jet>, const Processing&, ProcessingLog*);

// The whole chain on a double response.
Signal ProcessChannel(const Signal& raw, const Processing& spec, ProcessingLog* log);

// Moves t = 0 of every signal to the onset of `channels[origin_index]` (time_origin.h) and
// returns what was done, for the report. RatingError when the channel never reaches the
// threshold: the response cannot be put on the experiment's time axis.
std::string ShiftToTimeOrigin(double threshold,
                              const std::string& rule_text,
                              size_t origin_index,
                              std::vector<Signal*> channels,
                              ProcessingLog* log);

}  // namespace biofid::validation
