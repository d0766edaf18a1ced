// Evaluation interval: the part of a signal that is rated.
//
// Explicit: CutInterval keeps the samples with start <= t <= end (no new samples are made; a
// bound that falls between samples keeps the samples inside it). Automatic, in the manner of
// CORA (see docs/ratings.md, "Automatic interval"):
//   Y     = max |reference|
//   t_a   = first time |reference| >= a_thres Y        (default a_thres = 0.03)
//   t_b   = last time  |reference| >= b_thres Y        (default b_thres = 0.075)
//   start = t_a - a_eval (t_b - t_a),   end = t_b + b_delta_end (t_b - t_a)
// clipped to the reference's span. The parameter names and defaults are those of CORA 3.6 /
// CORAplus 4 (A_THRES 0.03, B_THRES 0.075, A_EVAL 0.01, B_DELTA_END 0.2); the way a_eval and
// b_delta_end widen the interval is biofid's reading of them and could not be checked against
// CORA itself.
//
//   EvaluationInterval iv = FindAutomaticInterval(reference, {}, &log);
//   Signal r = CutInterval(reference, iv, &log), c = CutInterval(candidate, iv, &log);
#pragma once

#include "core/field.h"
#include "core/signal.h"
#include "validation/processing/processing_log.h"

namespace biofid::validation {

struct EvaluationInterval {
  double start = 0;  // s
  double end = 0;    // s
};

struct AutoIntervalOptions {
  double a_thres = 0.03;
  double b_thres = 0.075;
  double a_eval = 0.01;
  double b_delta_end = 0.2;

  template <class A>
  void Serialize(A* a) {
    a->Visit("a_thres",
             &a_thres,
             {.doc = "start: first time |reference| reaches this fraction of its maximum",
              .optional = true,
              .gt = 0.0,
              .lt = 1.0});
    a->Visit("b_thres",
             &b_thres,
             {.doc = "end: last time |reference| reaches this fraction of its maximum",
              .optional = true,
              .gt = 0.0,
              .lt = 1.0});
    a->Visit("a_eval",
             &a_eval,
             {.doc = "widening of the start, as a fraction of the interval",
              .optional = true,
              .ge = 0.0,
              .le = 1.0});
    a->Visit("b_delta_end",
             &b_delta_end,
             {.doc = "widening of the end, as a fraction of the interval",
              .optional = true,
              .ge = 0.0,
              .le = 1.0});
  }
};

// Keeps the samples inside [iv.start, iv.end] (with 1e-9 of the sampling interval for
// round-off); at least 2 must remain (InputError otherwise).
Signal CutInterval(const Signal& s, const EvaluationInterval& iv, ProcessingLog* log);

// The CORA-style automatic interval of a reference signal (InputError for a reference that is
// zero everywhere: it has no response to find).
EvaluationInterval FindAutomaticInterval(const Signal& reference,
                                         const AutoIntervalOptions& options,
                                         ProcessingLog* log);

}  // namespace biofid::validation
