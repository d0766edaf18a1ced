#include "reports/results_json.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "reports/fast_json.h"

namespace biofid::reports {
namespace {

using nlohmann::json;
using validation::CaseResult;
using validation::CaseStatus;

// JSON has no NaN: a non-finite number would be written as null and read back as 0, a silently
// wrong number. Results never hold one (ratings guarantee finite scores); this is the check.
double Finite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::logic_error(fmt::format("non-finite {} in results", what));
  return v;
}

json CurveJson(const Curve& c, const std::string& role) {
  return {{"role", role},
          {"name", c.name},
          {"x_quantity", c.x_dimension.Name()},
          {"y_quantity", c.y_dimension.Name()},
          {"x", c.x},
          {"y", c.y}};
}

json CorridorJson(const validation::CorridorResult& c) {
  json j = {{"id", c.id},
            {"kind", c.kind},
            {"x", c.x},
            {"y", c.y},
            {"description", c.description},
            {"unavailable", c.unavailable},
            {"data_file", c.data_file}};
  if (c.provenance) {
    const auto& p = *c.provenance;
    j["provenance"] = {{"original", p.original},
                       {"doi", p.doi.value_or("")},
                       {"url", p.url.value_or("")},
                       {"digitized_by", p.source.by},
                       {"repository", p.source.repository},
                       {"commit", p.source.commit},
                       {"path", p.source.path},
                       {"page", p.source.page},
                       {"licence", p.licence},
                       {"notes", p.notes}};
  }
  json curves = json::array();
  if (c.corridor) {
    j["x_quantity"] = c.corridor->x_dimension.Name();
    j["y_quantity"] = c.corridor->y_dimension.Name();
    std::visit(
        [&](const auto& shape) {
          using S = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<S, corridors::TimeBand> ||
                        std::is_same_v<S, corridors::XyBand>) {
            curves.push_back(CurveJson(shape.lower, "lower"));
            curves.push_back(CurveJson(shape.upper, "upper"));
            if (shape.mean) curves.push_back(CurveJson(*shape.mean, "mean"));
          } else if constexpr (std::is_same_v<S, corridors::SpecimenSet>) {
            for (const auto& s : shape.curves) curves.push_back(CurveJson(s, "specimen"));
          } else {
            j["peak"] = {{"mean", shape.mean}, {"sd", shape.sd}};
            if (shape.time_mean) j["peak"]["time_mean"] = *shape.time_mean;
            if (shape.time_sd) j["peak"]["time_sd"] = *shape.time_sd;
          }
        },
        c.corridor->shape);
  }
  j["curves"] = curves;
  // a band biofid built from specimen curves: how, and from what (added within version 1)
  j["construction"] = c.construction;
  json built_from = json::array();
  if (c.specimens) {
    for (const auto& s : c.specimens->curves) built_from.push_back(CurveJson(s, "specimen"));
  }
  j["built_from"] = built_from;
  return j;
}

json RatingJson(const validation::RatingOutcome& o) {
  json j = {{"method", o.spec.method},
            {"corridor", o.spec.corridor},
            {"weight", o.spec.weight},
            {"options", o.spec.options},
            {"rated", o.result.has_value()},
            {"not_rated", o.not_rated}};
  if (o.result) {
    const auto& r = *o.result;
    j["score"] = Finite(r.score, "score");
    j["grade"] = validation::GradeOf(r.score);
    json sub = json::array();
    for (const auto& s : r.subscores)
      sub.push_back({{"name", s.name}, {"value", Finite(s.value, "subscore")}});
    j["subscores"] = sub;
    j["parameters"] = r.parameters;
    j["parameters_hash"] = r.parameters_hash;
    j["summary"] = r.summary;
    j["warnings"] = r.warnings;
  }
  return j;
}

json OptionalNumber(const std::optional<double>& v, const char* what) {
  return v ? json(Finite(*v, what)) : json(nullptr);
}

std::optional<double> NumberOrNull(const json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

json InjuryJson(const validation::InjuryCriterionResult& c) {
  return {{"name", c.name},
          {"value", Finite(c.value, "injury criterion")},
          {"unit", c.unit},
          {"limit", OptionalNumber(c.limit, "injury limit")},
          {"risk", OptionalNumber(c.risk, "injury risk")},
          {"risk_of", c.risk_of},
          {"source", c.source}};
}

json SweepJson(const validation::SweepResult& s) {
  json points = json::array();
  for (const auto& p : s.points) {
    points.push_back({{"x", Finite(p.x, "sweep x")},
                      {"model", Finite(p.model, "sweep model")},
                      {"target", OptionalNumber(p.target, "sweep target")},
                      {"target_low", OptionalNumber(p.target_low, "sweep target")},
                      {"target_high", OptionalNumber(p.target_high, "sweep target")},
                      {"label", p.label}});
  }
  return {{"id", s.id},
          {"description", s.description},
          {"x_name", s.x_name},
          {"y_name", s.y_name},
          {"x_quantity", s.x_dimension.Name()},
          {"y_quantity", s.y_dimension.Name()},
          {"x_unit", s.x_unit},
          {"y_unit", s.y_unit},
          {"points", points}};
}

json CaseJson(const CaseResult& c) {
  json citation = {{"authors", c.citation.authors},
                   {"year", c.citation.year},
                   {"title", c.citation.title},
                   {"venue", c.citation.venue},
                   {"doi", c.citation.doi.value_or("")},
                   {"url", c.citation.url.value_or("")}};
  json processing = json::array();
  for (const auto& p : c.processing) {
    processing.push_back(
        {{"name", p.name}, {"description", p.description}, {"parameters", p.parameters}});
  }
  json channels = json::array();
  for (const auto& ch : c.channels) {
    channels.push_back({{"name", ch.name},
                        {"quantity", ch.dimension.Name()},
                        {"unit", ch.unit},
                        {"description", ch.description},
                        {"peak", {{"value", ch.peak.value}, {"time", ch.peak.time}}},
                        {"time", ch.response.time},
                        {"value", ch.response.value}});
  }
  json corridors = json::array();
  for (const auto& k : c.corridors) corridors.push_back(CorridorJson(k));
  json ratings = json::array();
  for (const auto& r : c.ratings) ratings.push_back(RatingJson(r));
  json injury = json::array();
  for (const auto& k : c.injury_criteria) injury.push_back(InjuryJson(k));
  json sweeps = json::array();
  for (const auto& k : c.sweeps) sweeps.push_back(SweepJson(k));
  json j = {{"id", c.id},
            {"title", c.title},
            {"body_region", c.body_region},
            {"subject_type", c.subject_type},
            {"file", c.file},
            {"citation", citation},
            {"setup", c.setup},
            {"model", {{"part", c.model_part}, {"state", c.model_state}}},
            {"notes", c.notes},
            {"gate", {{"threshold", c.gate.threshold}, {"enabled", c.gate.enabled}}},
            {"status", validation::StatusName(c.status)},
            {"error", c.error},
            {"processing", processing},
            {"channels", channels},
            {"corridors", corridors},
            {"ratings", ratings},
            {"injury_criteria", injury},
            {"sweeps", sweeps},
            {"wall_time_s", c.wall_time},
            {"simulation_samples", c.simulation_samples}};
  if (c.score) {
    j["score"] = Finite(*c.score, "score");
    j["grade"] = validation::GradeOf(*c.score);
  } else {
    j["score"] = nullptr;
    j["grade"] = "";
  }
  return j;
}

CaseStatus StatusFromName(const std::string& s) {
  if (s == "passed") return CaseStatus::kPassed;
  if (s == "failed") return CaseStatus::kFailed;
  if (s == "not_rated") return CaseStatus::kNotRated;
  if (s == "errored") return CaseStatus::kErrored;
  throw std::invalid_argument(fmt::format("unknown status '{}'", s));
}

Dimension DimensionFromName(const std::string& name) {
  const auto d = Dimension::FromName(name);
  if (!d) throw std::invalid_argument(fmt::format("unknown quantity '{}'", name));
  return *d;
}

Curve CurveFrom(const json& j) {
  return Curve{.name = j.at("name"),
               .x_dimension = DimensionFromName(j.at("x_quantity")),
               .y_dimension = DimensionFromName(j.at("y_quantity")),
               .x = j.at("x").get<std::vector<double>>(),
               .y = j.at("y").get<std::vector<double>>()};
}

validation::CorridorResult CorridorFrom(const json& j) {
  validation::CorridorResult c{.id = j.at("id"),
                               .kind = j.at("kind"),
                               .x = j.at("x"),
                               .y = j.at("y"),
                               .description = j.at("description"),
                               .corridor = {},
                               .unavailable = j.at("unavailable"),
                               .provenance = {},
                               .data_file = j.at("data_file")};
  if (j.contains("provenance")) {
    const json& p = j["provenance"];
    corridors::Provenance prov;
    prov.original = p.at("original");
    if (!p.at("doi").get<std::string>().empty()) prov.doi = p.at("doi").get<std::string>();
    if (!p.at("url").get<std::string>().empty()) prov.url = p.at("url").get<std::string>();
    prov.source = {.by = p.at("digitized_by"),
                   .repository = p.at("repository"),
                   .commit = p.at("commit"),
                   .path = p.at("path"),
                   .page = p.at("page")};
    prov.licence = p.at("licence");
    prov.notes = p.at("notes");
    c.provenance = prov;
  }
  if (j.contains("x_quantity")) {
    corridors::Corridor k{.id = c.id,
                          .x_dimension = DimensionFromName(j["x_quantity"]),
                          .y_dimension = DimensionFromName(j["y_quantity"]),
                          .shape = {}};
    std::optional<Curve> lower, upper, mean;
    std::vector<Curve> specimens;
    for (const auto& cj : j.at("curves")) {
      const std::string role = cj.at("role");
      if (role == "lower")
        lower = CurveFrom(cj);
      else if (role == "upper")
        upper = CurveFrom(cj);
      else if (role == "mean")
        mean = CurveFrom(cj);
      else
        specimens.push_back(CurveFrom(cj));
    }
    if (c.kind == "time_band") {
      k.shape = corridors::TimeBand{lower.value(), upper.value(), mean};
    } else if (c.kind == "xy_band") {
      k.shape = corridors::XyBand{lower.value(), upper.value(), mean};
    } else if (c.kind == "specimens") {
      k.shape = corridors::SpecimenSet{specimens, k.x_dimension == Dimension::Time()};
    } else {
      const json& p = j.at("peak");
      corridors::PeakTarget t{.dimension = k.y_dimension,
                              .mean = p.at("mean"),
                              .sd = p.at("sd"),
                              .time_mean = {},
                              .time_sd = {}};
      if (p.contains("time_mean")) t.time_mean = p["time_mean"].get<double>();
      if (p.contains("time_sd")) t.time_sd = p["time_sd"].get<double>();
      k.shape = t;
    }
    c.corridor = std::move(k);
  }
  c.construction = j.value("construction", "");
  if (j.contains("built_from") && !j["built_from"].empty()) {
    corridors::SpecimenSet set;
    for (const auto& cj : j["built_from"]) set.curves.push_back(CurveFrom(cj));
    set.time_history = c.x == "time";
    c.specimens = std::move(set);
  }
  return c;
}

CaseResult CaseFrom(const json& j) {
  CaseResult c;
  c.id = j.at("id");
  c.title = j.at("title");
  c.body_region = j.at("body_region");
  c.subject_type = j.at("subject_type");
  c.file = j.at("file");
  const json& ci = j.at("citation");
  c.citation.authors = ci.at("authors").get<std::vector<std::string>>();
  c.citation.year = ci.at("year");
  c.citation.title = ci.at("title");
  c.citation.venue = ci.at("venue");
  if (!ci.at("doi").get<std::string>().empty()) c.citation.doi = ci.at("doi").get<std::string>();
  if (!ci.at("url").get<std::string>().empty()) c.citation.url = ci.at("url").get<std::string>();
  c.setup = j.at("setup");
  c.model_part = j.at("model").at("part");
  c.model_state = j.at("model").at("state");
  c.notes = j.at("notes");
  c.gate.threshold = j.at("gate").at("threshold");
  c.gate.enabled = j.at("gate").at("enabled");
  c.status = StatusFromName(j.at("status"));
  if (!j.at("score").is_null()) c.score = j.at("score").get<double>();
  c.error = j.at("error");
  for (const auto& p : j.at("processing"))
    c.processing.push_back({p.at("name"), p.at("description"), p.at("parameters")});
  for (const auto& ch : j.at("channels")) {
    validation::ChannelResult r;
    r.name = ch.at("name");
    r.dimension = DimensionFromName(ch.at("quantity"));
    r.unit = ch.at("unit");
    r.description = ch.at("description");
    r.response = Signal{.name = r.name,
                        .dimension = r.dimension,
                        .time = ch.at("time").get<std::vector<double>>(),
                        .value = ch.at("value").get<std::vector<double>>()};
    r.peak.value = ch.at("peak").at("value");
    r.peak.time = ch.at("peak").at("time");
    c.channels.push_back(std::move(r));
  }
  for (const auto& k : j.at("corridors")) c.corridors.push_back(CorridorFrom(k));
  for (const auto& rj : j.at("ratings")) {
    validation::RatingOutcome o;
    o.spec.method = rj.at("method");
    o.spec.corridor = rj.at("corridor");
    o.spec.weight = rj.at("weight");
    o.spec.options = rj.at("options").get<std::map<std::string, std::string>>();
    o.not_rated = rj.at("not_rated");
    if (rj.at("rated").get<bool>()) {
      validation::RatingResult r;
      r.method = o.spec.method;
      r.score = rj.at("score");
      for (const auto& s : rj.at("subscores")) r.subscores.push_back({s.at("name"), s.at("value")});
      r.parameters = rj.at("parameters");
      r.parameters_hash = rj.at("parameters_hash");
      r.summary = rj.at("summary");
      r.warnings = rj.at("warnings").get<std::vector<std::string>>();
      o.result = std::move(r);
    }
    c.ratings.push_back(std::move(o));
  }
  // injury_criteria and sweeps were added to schema version 1 later: absent means none
  for (const auto& k : j.value("injury_criteria", json::array())) {
    c.injury_criteria.push_back({.name = k.at("name"),
                                 .value = k.at("value"),
                                 .unit = k.at("unit"),
                                 .limit = NumberOrNull(k.at("limit")),
                                 .risk = NumberOrNull(k.at("risk")),
                                 .risk_of = k.at("risk_of"),
                                 .source = k.at("source")});
  }
  for (const auto& k : j.value("sweeps", json::array())) {
    validation::SweepResult s{.id = k.at("id"),
                              .description = k.at("description"),
                              .x_name = k.at("x_name"),
                              .y_name = k.at("y_name"),
                              .x_dimension = DimensionFromName(k.at("x_quantity")),
                              .y_dimension = DimensionFromName(k.at("y_quantity")),
                              .x_unit = k.at("x_unit"),
                              .y_unit = k.at("y_unit"),
                              .points = {}};
    for (const auto& p : k.at("points")) {
      s.points.push_back({.x = p.at("x"),
                          .model = p.at("model"),
                          .target = NumberOrNull(p.at("target")),
                          .target_low = NumberOrNull(p.at("target_low")),
                          .target_high = NumberOrNull(p.at("target_high")),
                          .label = p.at("label")});
    }
    c.sweeps.push_back(std::move(s));
  }
  c.wall_time = j.at("wall_time_s");
  c.simulation_samples = j.at("simulation_samples");
  return c;
}

}  // namespace

std::string ResultsToJson(const RunResult& run) {
  json params = json::object();
  for (const auto& [model, values] : run.parameters) {
    json m = json::object();
    for (const auto& v : values) m[v.path] = {{"value", v.value}, {"unit", v.unit}};
    params[model] = m;
  }
  const StatusCounts n = CountStatuses(run.tests);
  json tests = json::array();
  for (const auto& t : run.tests) tests.push_back(CaseJson(t));
  json j = {{"schema", "biofid-results"},
            {"schema_version", run.schema_version},
            {"run_id", run.run_id},
            {"biofid_version", run.biofid_version},
            {"commit", run.commit},
            {"created", run.created},
            {"catalog", run.catalog},
            {"parameter_set", run.parameter_set},
            {"parameter_set_file", run.parameter_set_file},
            {"parameter_hash", run.parameter_hash},
            {"parameters", params},
            {"wall_time_s", run.wall_time},
            {"summary",
             {{"total", n.total()},
              {"passed", n.passed},
              {"failed", n.failed},
              {"not_rated", n.not_rated},
              {"errored", n.errored}}},
            {"tests", tests}};
  return j.dump(1) + "\n";
}

RunResult ParseResults(const std::string& text, const std::string& file) {
  json j;
  try {
    j = ParseJsonFast(text);  // results files are mostly numbers: reports/fast_json.h
  } catch (const JsonSyntaxError& e) {
    ThrowInputError({.file = file,
                     .rule = fmt::format(
                         "not a readable results file (truncated or malformed JSON: {})", e.what()),
                     .fix = "re-run `biofid run` to write it again"});
  }
  if (!j.is_object() || j.value("schema", "") != "biofid-results") {
    ThrowInputError({.file = file, .key = "schema", .rule = "is not a biofid results file"});
  }
  const int version = j.value("schema_version", -1);
  if (version != kResultsSchemaVersion) {
    ThrowInputError(
        {.file = file,
         .key = "schema_version",
         .value = std::to_string(version),
         .rule =
             fmt::format("this biofid reads results of schema version {}", kResultsSchemaVersion),
         .fix = "re-run the catalog with this biofid, or use the biofid that wrote the file"});
  }
  RunResult run;
  try {
    run.schema_version = version;
    run.run_id = j.value("run_id", "");  // added to version 1 later: absent in older files
    run.biofid_version = j.at("biofid_version");
    run.commit = j.at("commit");
    run.created = j.at("created");
    run.catalog = j.at("catalog");
    run.parameter_set = j.at("parameter_set");
    run.parameter_set_file = j.at("parameter_set_file");
    run.parameter_hash = j.at("parameter_hash");
    for (const auto& [model, values] : j.at("parameters").items()) {
      for (const auto& [path, v] : values.items())
        run.parameters[model].push_back({path, v.at("value"), v.at("unit")});
    }
    run.wall_time = j.at("wall_time_s");
    for (const auto& t : j.at("tests")) run.tests.push_back(CaseFrom(t));
  } catch (const std::exception& e) {
    ThrowInputError(
        {.file = file,
         .rule = fmt::format("the results file is incomplete or inconsistent: {}", e.what())});
  }
  return run;
}

RunResult ReadResults(const std::filesystem::path& file) {
  // One read of the whole file: a results file runs to tens of MB, and streaming it through
  // an ostringstream (core ReadFile) costs more than parsing it.
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) ThrowInputError({.file = file.string(), .rule = "cannot open the file"});
  std::string text(static_cast<size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (!in) ThrowInputError({.file = file.string(), .rule = "cannot read the file"});
  return ParseResults(text, file.string());
}

}  // namespace biofid::reports
