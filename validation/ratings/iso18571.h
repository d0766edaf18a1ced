// ISO/TS 18571 objective rating of a candidate (CAE) signal against a reference (test) signal,
// as the public reference code of the 2024 edition (TU Graz) computes it, with defined answers
// where that code returns NaN. The algorithm, step by step, with the tie-breaks that decide
// results on real data, is in docs/ratings.md and ../shared/rating-vectors/algorithm.md.
//
//   Z   corridor score   mean over samples of ((d_o - |T-C|)/(d_o - d_i))^k_z, clipped to [0,1],
//                        d_i = a_0 max|T|, d_o = b_0 max|T|
//   EP  phase score      ((s - n_eps)/s)^k_p, n_eps = shift maximising Pearson's rho (<= s = 0.2 N)
//   EM  magnitude score  ((eps_m - e_mag)/eps_m)^k_m, e_mag = sum|C_w - T_w| / sum|T_w| along the
//                        DTW path of the shifted pair (band ceil(0.1 m))
//   ES  slope score      ((e_s - e_slope)/e_s)^k_s, e_slope = L1 error of 9-point-smoothed slopes
//   R = 0.4 Z + 0.2 EP + 0.2 EM + 0.2 ES;  grade: excellent > 0.94, good > 0.80, fair > 0.58, poor
//
// It reproduces the 23 reference vectors with an agreed answer to 1e-6 (tests/validation/
// ratings/iso18571_vectors_test.cc). Where the reference gives NaN, biofid answers (with a
// warning naming the case):
//  - reference zero everywhere: the corridors have zero width, Z = fraction of samples where the
//    candidate equals the reference exactly (the limit of the corridor as its width goes to 0);
//    no phase shift (correlation undefined, EP = 1); EM and ES are 1 when the candidate is zero
//    too and 0 otherwise. Both zero: every score is 1.
//  - constant reference or candidate (correlation undefined): no phase shift, EP = 1, as in the
//    reference; a constant reference has slope zero, so ES = 1 only for a constant candidate.
// Signals must have at least 9 samples (the slope's 9-point smoothing); shifts that would leave
// fewer than 9 are not tried (the reference raises there).
//
//   RatingResult r = RateIso18571(reference, candidate, {});
//   // r.subscores: Z, EP, EM, ES, R, then shift_samples, shift_s, correlation, ...
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/field.h"
#include "core/signal.h"
#include "validation/ratings/rating.h"

namespace biofid::validation {

struct Iso18571Options {
  double a_0 = 0.05;                 // inner corridor half-width / max|T|
  double b_0 = 0.5;                  // outer corridor half-width / max|T|
  int k_z = 2;                       // corridor exponent
  int k_p = 1;                       // phase exponent
  int k_m = 1;                       // magnitude exponent
  int k_s = 1;                       // slope exponent (fixed 1 in the reference code)
  double eps_m = 0.5;                // magnitude error at which EM reaches 0
  double e_s = 2.0;                  // slope error at which ES reaches 0
  double max_shift_fraction = 0.2;   // largest phase shift / N (= 1 - init_min)
  double dtw_window_fraction = 0.1;  // Sakoe-Chiba band radius / m
  double w_z = 0.4;
  double w_p = 0.2;
  double w_m = 0.2;
  double w_s = 0.2;
  std::string alignment = "reference_grid";  // how different time grids are brought together

  template <class A>
  void Serialize(A* a) {
    a->Visit("a_0",
             &a_0,
             {.doc = "inner corridor half-width as a fraction of max|reference|",
              .optional = true,
              .ge = 0.0,
              .lt = 1.0});
    a->Visit("b_0",
             &b_0,
             {.doc = "outer corridor half-width as a fraction of max|reference|",
              .optional = true,
              .gt = 0.0});
    a->Visit(
        "k_z", &k_z, {.doc = "corridor exponent", .optional = true, .one_of = {"1", "2", "3"}});
    a->Visit("k_p", &k_p, {.doc = "phase exponent", .optional = true, .one_of = {"1", "2", "3"}});
    a->Visit(
        "k_m", &k_m, {.doc = "magnitude exponent", .optional = true, .one_of = {"1", "2", "3"}});
    a->Visit("k_s", &k_s, {.doc = "slope exponent", .optional = true, .one_of = {"1", "2", "3"}});
    a->Visit(
        "eps_m", &eps_m, {.doc = "magnitude error at which EM is 0", .optional = true, .gt = 0.0});
    a->Visit("e_s", &e_s, {.doc = "slope error at which ES is 0", .optional = true, .gt = 0.0});
    a->Visit("max_shift_fraction",
             &max_shift_fraction,
             {.doc = "largest phase shift as a fraction of the samples (1 - init_min)",
              .optional = true,
              .gt = 0.0,
              .lt = 1.0});
    a->Visit("dtw_window_fraction",
             &dtw_window_fraction,
             {.doc = "DTW band radius as a fraction of the samples",
              .optional = true,
              .gt = 0.0,
              .le = 1.0});
    a->Visit("w_z", &w_z, {.doc = "weight of Z", .optional = true, .ge = 0.0, .le = 1.0});
    a->Visit("w_p", &w_p, {.doc = "weight of EP", .optional = true, .ge = 0.0, .le = 1.0});
    a->Visit("w_m", &w_m, {.doc = "weight of EM", .optional = true, .ge = 0.0, .le = 1.0});
    a->Visit("w_s", &w_s, {.doc = "weight of ES", .optional = true, .ge = 0.0, .le = 1.0});
    a->Visit("alignment",
             &alignment,
             {.doc = "different time grids: reference_grid (cut to the common interval, "
                     "candidate interpolated on the reference samples) or none (an error)",
              .optional = true,
              .one_of = {"reference_grid", "none"}});
  }
};

// Throws InputError when the options break a rule the field bounds cannot express (a_0 < b_0,
// weights summing to 1 within 1e-9).
void CheckIso18571Options(const Iso18571Options& options);

// The inner corridor as a band around the reference instead of T +- a_0 max|T| (band ratings):
// per-sample bounds; the score falls from 1 at the band's edge to 0 at (b_0 - a_0) max|T|
// outside it, which is the standard corridor when lower/upper = T -+ a_0 max|T|.
struct InnerCorridor {
  std::span<const double> lower;
  std::span<const double> upper;
};

struct Iso18571Scores {
  double Z = 0, EP = 0, EM = 0, ES = 0, R = 0;
  size_t samples = 0;                 // N
  size_t shift = 0;                   // n_eps [samples]
  size_t reference_start = 0;         // first sample of the shifted reference
  size_t candidate_start = 0;         // first sample of the shifted candidate
  size_t shifted_length = 0;          // m
  std::optional<double> correlation;  // rho at the shift; empty when undefined
  size_t dtw_path_length = 0;
  std::optional<double> magnitude_error;  // e_mag; empty when sum|T_w| = 0
  std::optional<double> slope_error;      // e_slope; empty when sum|T'| = 0
  double reference_norm = 0;              // max|T|
  std::vector<std::string> warnings;
};

// Scores two sample sequences on one uniform grid (same length >= 9, finite: checked by the
// caller or by RateIso18571). `inner` replaces the standard inner corridor when given.
// `search_phase` false skips the phase search (n_eps = 0, EP = 1), for parametrisations that
// fix both ends (x-y curves along arc length).
Iso18571Scores ScoreIso18571(std::span<const double> reference,
                             std::span<const double> candidate,
                             const Iso18571Options& options,
                             const InnerCorridor* inner = nullptr,
                             bool search_phase = true);

// Validates and aligns two signals, scores them and fills a RatingResult (method "iso18571").
// `reference_text` says how the reference was formed (default "reference=signal"; it goes into
// the parameters), `description` what it is, for the summary.
RatingResult RateIso18571(const Signal& reference,
                          const Signal& candidate,
                          const Iso18571Options& options,
                          const std::string& reference_text = "reference=signal\n",
                          const std::string& description = "");

// Builds the RatingResult of `scores` (shared with the band variant, method "iso18571_band").
// `dt` converts the shift to seconds; `reference_text` says what the reference was (it goes
// into the parameters).
RatingResult MakeIso18571Result(const Iso18571Scores& scores,
                                const Iso18571Options& options,
                                double dt,
                                const std::string& reference_text,
                                const std::string& summary_prefix,
                                const std::string& method = "iso18571");

}  // namespace biofid::validation
