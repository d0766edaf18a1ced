// biofid score: rate a candidate against a reference from files, the way the catalog rates a
// test (docs/ratings.md, "biofid score"; docs/cli.md).
//
//   biofid score --method iso18571 reference.csv candidate.csv
//   biofid score --method iso18571 specimens.csv cand.csv          # their mean is the reference
//   biofid score --method containment band.csv cand.csv            # columns lower, upper[, mean]
//   biofid score --method peak --xy --lower lo --upper up fd.csv model_fd.csv --prescribed-x
//   biofid score --method cora ref.csv cand.csv --json --option k_v=10 --window 0ms..response_peak
//
// The files are read into a corridor or a reference signal (cli/score_inputs.h), then the
// catalog's own steps run: the candidate is resampled as `processing.sample_interval` does
// (--resample), put on the time origin as `processing.time_origin` does (--time-origin), a
// specimen set built into a band as `construct:` does (--construct), and rated through the
// runner's RateOne with the rating window (--window): the catalog and this command share one
// code path. Prints the score, the sub-scores, the window, warnings and the hash of the rating
// parameters; with --json one JSON object whose keys include the sub-scores (Z, EP, EM, ES, R
// for ISO/TS 18571; counts are integers).
// Exit: 0 rated, 2 bad input (a message names the file, line, column and rule).
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/score_inputs.h"
#include "core/diagnostics.h"
#include "core/units.h"
#include "validation/loader/corridor_preparation.h"
#include "validation/processing/time_origin.h"
#include "validation/ratings/options.h"
#include "validation/ratings/rate.h"
#include "validation/runner/processing.h"
#include "validation/runner/rate.h"

namespace biofid::cli {
namespace {

struct ScoreArgs {
  std::string method = "iso18571";
  std::string reference;
  std::string candidate;
  bool json = false;
  std::vector<std::string> options;
  ScoreInputOptions input;
  std::string resample;
  std::string window;
  std::string time_origin;
  std::string construct;
  std::vector<std::string> construct_options;
  std::string xy_part;
  bool prescribed_x = false;
};

// key=value items into a map; every malformed one is a diagnostic.
std::map<std::string, std::string> KeyValues(const std::vector<std::string>& items,
                                             const char* option) {
  std::map<std::string, std::string> map;
  Diagnostics diag;
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      diag.Add({.key = option,
                .value = item,
                .rule = "must be key=value",
                .fix = fmt::format("e.g. {} k_z=2", option)});
      continue;
    }
    map[item.substr(0, eq)] = item.substr(eq + 1);
  }
  diag.ThrowIfAny();
  return map;
}

double TimeOption(const std::string& text, const char* option) {
  const Quantity q = ParseQuantity(text, Dimension::Time());
  if (!q.ok() || !(q.si > 0)) {
    ThrowInputError({.key = option,
                     .value = text,
                     .rule = q.ok() ? "must be > 0" : q.error,
                     .fix = "e.g. '0.1 ms' or 1e-4"});
  }
  return q.si;
}

// "START..END", either side optional.
validation::RatingWindowSpec WindowOption(const std::string& text) {
  const size_t dots = text.find("..");
  if (dots == std::string::npos) {
    ThrowInputError({.key = "--window",
                     .value = text,
                     .rule = "must be START..END",
                     .fix = "e.g. 'reference..response_peak' or '0 ms..20 ms'"});
  }
  validation::RatingWindowSpec w;
  const std::string a = text.substr(0, dots), b = text.substr(dots + 2);
  if (!a.empty()) w.start = a;
  if (!b.empty()) w.end = b;
  return w;
}

// ConstructionOptions from key=value text, read strictly as the catalog's `construct:` block is
// (the same Serialize declaration: bounds, units, unknown keys with a "did you mean").
corridors::ConstructionOptions Construction(const ScoreArgs& a) {
  validation::OptionMap map = KeyValues(a.construct_options, "--construct-option");
  map["method"] = a.construct;
  Diagnostics diag;
  const auto c = validation::ReadOptions<corridors::ConstructionOptions>(
      map, "--construct-option", "biofid score", &diag);
  diag.ThrowIfAny();
  return c;
}

// The candidate's channels ("y", and "x" for x-y) processed as the catalog's
// `processing.sample_interval` does (--resample), with a reference signal likewise.
std::vector<validation::ChannelResult> ProcessedChannels(const ScoreArgs& a,
                                                         const ScoreCandidate& cand,
                                                         ScoreReference* ref) {
  validation::Processing processing;
  if (!a.resample.empty()) processing.sample_interval = TimeOption(a.resample, "--resample");
  std::vector<validation::ChannelResult> channels;
  auto channel = [&](const std::string& name, const Signal& raw) {
    validation::ChannelResult c{.name = name,
                                .dimension = raw.dimension,
                                .unit = raw.dimension.SiUnit(),
                                .description = name,
                                .response = validation::ProcessChannel(raw, processing, nullptr),
                                .peak = {}};
    c.response.name = a.candidate;
    return c;
  };
  channels.push_back(channel("y", cand.y));
  if (cand.x) channels.push_back(channel("x", *cand.x));
  if (ref->signal && processing.sample_interval) {
    *ref->signal = validation::ProcessChannel(*ref->signal, processing, nullptr);
  }
  return channels;
}

// --time-origin: the candidate's, and every reference curve's own, as the catalog's
// `processing.time_origin` does.
void ShiftToOrigin(const ScoreArgs& a,
                   std::vector<validation::ChannelResult>* channels,
                   ScoreReference* ref) {
  const Quantity q = ParseQuantity(a.time_origin, channels->front().dimension);
  if (!q.ok() || !(q.si > 0)) {
    ThrowInputError({.key = "--time-origin",
                     .value = a.time_origin,
                     .rule = q.ok() ? "must be > 0" : q.error,
                     .fix = "the candidate's magnitude at the onset, e.g. '0.5 kN'"});
  }
  const validation::TimeOriginRule rule{
      .channel = "y", .threshold = q.si, .text = validation::DescribeOrigin("y", a.time_origin)};
  std::vector<Signal*> signals;
  for (auto& c : *channels) signals.push_back(&c.response);
  try {
    validation::ShiftToTimeOrigin(rule.threshold, rule.text, 0, signals, nullptr);
  } catch (const validation::RatingError& e) {
    ThrowInputError({.file = a.candidate, .key = "--time-origin", .rule = e.what()});
  }
  if (ref->corridor) {
    Diagnostics diag;
    validation::ShiftCorridorsToOrigin(rule, {{.y = "y", .corridor = &*ref->corridor}}, &diag);
    diag.ThrowIfAny();
  } else if (ref->signal) {
    const auto t0 = validation::OnsetTime(ref->signal->time, ref->signal->value, rule.threshold);
    if (!t0) {
      ThrowInputError({.file = a.reference,
                       .key = "--time-origin",
                       .value = a.time_origin,
                       .rule = "the reference never reaches the threshold"});
    }
    validation::ShiftTime(-*t0, &ref->signal->time);
  }
}

// --construct and --xy-part on the reference corridor, as the catalog's `construct:` and
// `xy_part:` do.
void PrepareCorridor(const ScoreArgs& a, ScoreReference* ref) {
  if (!a.construct.empty()) {
    if (!ref->corridor || ref->corridor->kind != "specimens") {
      ThrowInputError(
          {.file = a.reference,
           .key = "--construct",
           .value = a.construct,
           .rule = "builds a band from specimens; the reference is not a specimen set"});
    }
    validation::ConstructBand(Construction(a), &*ref->corridor);
  }
  if (!a.xy_part.empty()) {
    if (a.xy_part != "loading" && a.xy_part != "loading_and_unloading") {
      ThrowInputError({.key = "--xy-part",
                       .value = a.xy_part,
                       .rule = "must be loading or loading_and_unloading"});
    }
    if (ref->corridor) validation::SetXyPart(a.xy_part, &*ref->corridor);
  }
}

// The result as one JSON object (--json): the sub-scores as keys too, counts as integers.
void PrintJson(const ScoreArgs& a,
               const ScoreReference& ref,
               const validation::RatingOutcome& o,
               const std::vector<std::string>& warnings) {
  const validation::RatingResult& r = *o.result;
  nlohmann::json j;
  j["method"] = r.method;
  j["score"] = r.score;
  j["grade"] = validation::GradeOf(r.score);
  nlohmann::json sub = nlohmann::json::object();
  for (const auto& s : r.subscores) {
    const nlohmann::json v = validation::IsCountSubScore(s.name)
                                 ? nlohmann::json(static_cast<long long>(std::llround(s.value)))
                                 : nlohmann::json(s.value);
    j[s.name] = v;
    sub[s.name] = v;
  }
  j["subscores"] = sub;
  j["summary"] = r.summary;
  j["warnings"] = warnings;
  j["parameters"] = r.parameters;
  j["parameters_hash"] = r.parameters_hash;
  j["reference"] = a.reference;
  j["reference_read_as"] = ref.description;
  j["candidate"] = a.candidate;
  if (o.rated) {
    j["window"] = {{"start_s", o.rated->start}, {"end_s", o.rated->end}, {"rule", o.rated->rule}};
  }
  std::cout << j.dump(2) << "\n";
}

void PrintText(const validation::RatingOutcome& o, const std::vector<std::string>& warnings) {
  const validation::RatingResult& r = *o.result;
  fmt::print("{}\n", r.summary);
  fmt::print("score {:.6f} ({})\n", r.score, validation::GradeOf(r.score));
  for (const auto& s : r.subscores) {
    if (validation::IsCountSubScore(s.name)) {
      fmt::print("  {:<16} {}\n", s.name, std::llround(s.value));
    } else {
      fmt::print("  {:<16} {:.6g}\n", s.name, s.value);
    }
  }
  if (o.rated) {
    fmt::print(
        "rated {:.6g} s to {:.6g} s (window {})\n", o.rated->start, o.rated->end, o.rated->rule);
  }
  for (const auto& w : warnings) fmt::print("warning: {}\n", w);
  fmt::print("parameters hash {}\n", r.parameters_hash);
}

int Score(const ScoreArgs& a) {
  const validation::OptionMap options = KeyValues(a.options, "--option");
  ScoreReference ref = ReadScoreReference(a.reference, a.input);
  ScoreCandidate cand = ReadScoreCandidate(a.candidate, a.input);
  if (!cand.has_time && (!a.window.empty() || !a.time_origin.empty() || !a.resample.empty())) {
    ThrowInputError({.file = a.candidate,
                     .key = !a.window.empty()        ? "--window"
                            : !a.time_origin.empty() ? "--time-origin"
                                                     : "--resample",
                     .rule = "the x-y candidate has no time column",
                     .fix = "give (time, x, y) columns"});
  }

  std::vector<validation::ChannelResult> channels = ProcessedChannels(a, cand, &ref);
  if (!a.time_origin.empty()) ShiftToOrigin(a, &channels, &ref);
  PrepareCorridor(a, &ref);

  // rated through the runner's one path
  validation::CorridorResult corridor;
  validation::RatingTarget target;
  if (ref.corridor) {
    const validation::LoadedCorridor& c = *ref.corridor;
    corridor = {.id = c.id,
                .kind = c.kind,
                .x = a.input.xy ? "x" : "time",
                .y = "y",
                .description = ref.description,
                .corridor = c.corridor,
                .specimens = c.specimens,
                .construction = c.construction,
                .unavailable = {},
                .provenance = c.provenance,
                .data_file = c.data_file,
                .transformations = c.transformations};
    target.corridor = &corridor;
  } else {
    target.reference = &*ref.signal;
    target.y = "y";
  }
  const validation::RatingSpec spec{
      .method = a.method, .corridor = corridor.id, .weight = 1.0, .options = options, .window = {}};
  validation::RatingContext context{.origin = "biofid score", .window = {}, .prescribed = {}};
  if (!a.window.empty()) context.window = WindowOption(a.window);
  if (a.prescribed_x) context.prescribed.push_back("x");
  const validation::RatingOutcome o = validation::RateOne(spec, target, channels, context);
  const validation::RatingResult& r = *o.result;
  std::vector<std::string> warnings = cand.warnings;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());

  if (a.json) {
    PrintJson(a, ref, o, warnings);
  } else {
    PrintText(o, warnings);
  }
  return kExitOk;
}

}  // namespace

void AddScoreCommand(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<ScoreArgs>();
  auto* sub = app.add_subcommand(
      "score",
      "Rate a candidate (CSV) against a reference signal, specimen set or corridor, as the catalog "
      "rates a test");
  sub->add_option("--method",
                  a->method,
                  "iso18571, iso18571_band, cora, biorank, peak or containment (docs/ratings.md)")
      ->capture_default_str();
  sub->add_option("reference",
                  a->reference,
                  "reference: a corridor data file with its sidecar, or a CSV (time + one value "
                  "column, one per specimen, or lower/upper[/mean] columns; --xy: x-y pairs)")
      ->required();
  sub->add_option("candidate", a->candidate, "candidate CSV: time,value (--xy: time,x,y or x,y)")
      ->required();
  sub->add_flag("--json", a->json, "print one JSON object");
  sub->add_option(
      "--option", a->options, "rating option key=value (repeatable), see docs/ratings.md");
  sub->add_flag("--xy", a->input.xy, "x-y cross-plots (force over deflection) instead of time");
  sub->add_option("--lower", a->input.lower, "the band's lower curve (a column or curve name)");
  sub->add_option("--upper", a->input.upper, "the band's upper curve");
  sub->add_option("--mean", a->input.mean, "the band's published mean curve");
  sub->add_option("--specimens", a->input.specimens, "the specimens' curves (default: all)")
      ->delimiter(',');
  sub->add_option("--construct", a->construct, "build a band from the specimens: arcgen or meansd")
      ->check(CLI::IsMember({"arcgen", "meansd"}));
  sub->add_option("--construct-option",
                  a->construct_options,
                  "construction option key=value (k_sd, points, sd, step, grid, warp_points)");
  sub->add_option("--resample",
                  a->resample,
                  "resample the candidate (and a reference signal) onto this step, e.g. '0.1 ms'");
  sub->add_option("--window",
                  a->window,
                  "rating window START..END: reference, response, response_peak or a time");
  sub->add_option("--time-origin",
                  a->time_origin,
                  "t = 0 where each curve first reaches this magnitude, e.g. '0.5 kN'");
  sub->add_option("--xy-part", a->xy_part, "x-y: loading or loading_and_unloading");
  sub->add_flag(
      "--prescribed-x",
      a->prescribed_x,
      "x-y: the setup prescribes x (a deflection-controlled test): its peak is not scored");
  sub->add_option(
         "--time-unit", a->input.time_unit, "unit of the time columns without a [unit] header")
      ->capture_default_str();
  sub->add_option("--value-unit",
                  a->input.value_unit,
                  "unit of the value columns without a [unit] header (default SI)");
  sub->add_option("--x-unit", a->input.x_unit, "x-y: unit of x columns without a [unit] header");
  sub->add_option("--y-unit", a->input.y_unit, "x-y: unit of y columns without a [unit] header");
  sub->add_option("--quantity",
                  a->input.quantity,
                  "what the values are (force, acceleration, ...), checks units");
  sub->add_option("--x-quantity", a->input.x_quantity, "x-y: what x is (length, angle, ...)");
  sub->callback([a, exit_code] { *exit_code = RunGuarded([&] { return Score(*a); }); });
}

}  // namespace biofid::cli
