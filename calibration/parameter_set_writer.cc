#include "calibration/parameter_set_writer.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace biofid::calibration {
namespace {

// Enough digits that a written set reproduces the fit's scores (relative 1e-10).
constexpr int kValueDigits = 12;

std::string Score(const std::optional<double>& s) { return s ? fmt::format("{:.3f}", *s) : "-"; }

std::string Indent(const std::string& text, const std::string& prefix) {
  std::string out;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    const std::string line =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    out += prefix + line + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string OriginText(const CalibrationResult& r) {
  const Problem& p = *r.problem;
  std::string fitted, held;
  for (const auto& s : r.scores) {
    std::string& list = s.held_out ? held : fitted;
    if (!list.empty()) list += ", ";
    list += fmt::format("{} {} -> {}", s.id, Score(s.before), Score(s.after));
  }
  return fmt::format(
      "biofid calibrate {} (problem '{}', file hash {}) at commit {}; {} {}, cost {:.6g} -> "
      "{:.6g}, "
      "{}{}; start values: {}; fitted (score before -> after): {}; held out: {}",
      p.file,
      p.name,
      p.file_hash,
      r.commit,
      r.fit.backend,
      r.fit.method,
      r.fit.initial_cost,
      r.fit.final_cost,
      r.fit.termination,
      r.fit.interrupted ? " (INTERRUPTED: best point so far)" : "",
      p.start_from.empty() ? p.body_model->name + " defaults" : p.start_from,
      fitted.empty() ? "none" : fitted,
      held.empty() ? "none" : held);
}

}  // namespace

std::string FormatQuantity(double si, const std::string& unit, Dimension dimension, int digits) {
  const double factor = SiFactor(unit, dimension);
  return fmt::format("{:.{}g} {}", si / factor, digits, unit);
}

std::string ParameterTableText(const CalibrationResult& r) {
  const Problem& p = *r.problem;
  std::string out = fmt::format(
      "{:<28} {:>16} {:>12} {:>16} {:>27}\n", "parameter", "value", "sd", "start", "bounds");
  for (size_t i = 0; i < p.parameters.size(); ++i) {
    const FreeParameter& f = p.parameters[i];
    const double v = r.fit.values[i];
    std::string sd = "-";
    if (r.fit.covariance) sd = FormatQuantity(r.fit.covariance->sd[i], f.unit, f.dimension, 3);
    out += fmt::format("{:<28} {:>16} {:>12} {:>16} {:>27}\n",
                       f.name,
                       FormatQuantity(v, f.unit, f.dimension, 6),
                       sd,
                       FormatQuantity(f.initial, f.unit, f.dimension, 6),
                       fmt::format("[{:.4g}, {:.4g}] {}",
                                   f.lower / SiFactor(f.unit, f.dimension),
                                   f.upper / SiFactor(f.unit, f.dimension),
                                   f.unit));
  }
  return out;
}

std::string ScoreTableText(const CalibrationResult& r) {
  std::string out = fmt::format("{:<28} {:<9} {:>7} {:>7} {:>7}  {}\n",
                                "test",
                                "role",
                                "before",
                                "after",
                                "gate",
                                "status after");
  for (const auto& s : r.scores) {
    out += fmt::format("{:<28} {:<9} {:>7} {:>7} {:>7.2f}  {}\n",
                       s.id,
                       s.held_out ? "held out" : "fitted",
                       Score(s.before),
                       Score(s.after),
                       s.threshold,
                       s.status_after);
  }
  return out;
}

std::string CalibratedParameterSetText(const CalibrationResult& r) {
  const Problem& p = *r.problem;
  std::string out;
  out += fmt::format("# Calibrated parameter set written by `biofid calibrate {}`.\n", p.file);
  out += "# Values not listed keep the body model's defaults. Uncertainty: 1 SD from the Ceres\n";
  out +=
      "# covariance of the corridor residuals (linearised; corridor half-width read as 1 SD).\n#\n";
  out += Indent(ParameterTableText(r), "#   ");
  if (r.fit.covariance && p.parameters.size() > 1) {
    out += "#\n# correlation:\n";
    for (size_t i = 0; i < p.parameters.size(); ++i) {
      std::string row;
      for (double c : r.fit.covariance->correlation[i]) row += fmt::format(" {:6.3f}", c);
      out += fmt::format("#   {:<28}{}\n", p.parameters[i].name, row);
    }
  }
  out += "#\n# scores (validation::Runner, as `biofid run` reports them):\n";
  out += Indent(ScoreTableText(r), "#   ");
  for (const auto& w : r.fit.warnings) out += "# warning: " + w + "\n";
  out += fmt::format("name: {}\n", p.name);
  out += fmt::format("body_model: {}\n", p.body_model->name);
  out += "origin: |\n" + Indent(OriginText(r), "  ");
  out += "values:\n";
  for (size_t i = 0; i < p.parameters.size(); ++i) {
    const FreeParameter& f = p.parameters[i];
    std::string comment;
    if (r.fit.covariance) {
      const double sd = r.fit.covariance->sd[i];
      comment = fmt::format("  # sd {} ({:.2g} %)",
                            FormatQuantity(sd, f.unit, f.dimension, 3),
                            100.0 * sd / std::abs(r.fit.values[i]));
    }
    for (size_t k = 0; k < f.paths.size(); ++k) {
      const auto& spec = p.body_model->parameters.spec(f.indices[k]);
      out += fmt::format("  {}: {}{}\n",
                         f.paths[k],
                         FormatQuantity(r.fit.values[i], spec.unit, spec.dimension, kValueDigits),
                         comment);
    }
  }
  if (r.fit.covariance) {
    // 1 SD per path, in the file's own units: read back by solver::LoadParameterSet
    out += "uncertainty:\n";
    for (size_t i = 0; i < p.parameters.size(); ++i) {
      const FreeParameter& f = p.parameters[i];
      for (size_t k = 0; k < f.paths.size(); ++k) {
        const auto& spec = p.body_model->parameters.spec(f.indices[k]);
        out += fmt::format(
            "  {}: {}\n",
            f.paths[k],
            FormatQuantity(r.fit.covariance->sd[i], spec.unit, spec.dimension, kValueDigits));
      }
    }
  }
  return out;
}

std::string FitReportJson(const CalibrationResult& r) {
  const Problem& p = *r.problem;
  const FitResult& f = r.fit;
  nlohmann::ordered_json j;
  j["schema"] = "biofid.calibration.fit/1";
  j["problem"] = {{"name", p.name},
                  {"file", p.file},
                  {"file_hash", p.file_hash},
                  {"body_model", p.body_model->name},
                  {"start_from", p.start_from.empty() ? "defaults" : p.start_from},
                  {"seed", p.seed}};
  j["commit"] = r.commit;
  j["fit"] = {{"backend", f.backend},
              {"method", f.method},
              {"termination", f.termination},
              {"converged", f.converged},
              {"usable", f.usable},
              {"interrupted", f.interrupted},
              {"initial_cost", f.initial_cost},
              {"final_cost", f.final_cost},
              {"iterations", f.iterations},
              {"evaluations", f.evaluations},
              {"block_evaluations", f.block_evaluations},
              {"jet_block_evaluations", f.jet_block_evaluations},
              {"failed_evaluations", f.failed_evaluations},
              {"wall_time_s", f.wall_time}};
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (size_t i = 0; i < p.parameters.size(); ++i) {
    const FreeParameter& fp = p.parameters[i];
    nlohmann::ordered_json e = {{"name", fp.name},
                                {"paths", fp.paths},
                                {"si_unit", fp.dimension.SiUnit()},
                                {"value", f.values[i]},
                                {"initial", fp.initial},
                                {"lower", fp.lower},
                                {"upper", fp.upper}};
    if (f.covariance) e["sd"] = f.covariance->sd[i];
    if (fp.prior_mean) e["prior"] = {{"mean", *fp.prior_mean}, {"sd", *fp.prior_sd}};
    params.push_back(e);
  }
  j["parameters"] = params;
  if (f.covariance) {
    j["covariance"] = {{"covariance_si", f.covariance->covariance},
                       {"correlation", f.covariance->correlation},
                       {"singular_values", f.covariance->singular_values},
                       {"rank", f.covariance->rank},
                       {"pseudo_inverse", f.covariance->pseudo_inverse}};
  }
  nlohmann::ordered_json scores = nlohmann::ordered_json::array();
  for (const auto& s : r.scores) {
    nlohmann::ordered_json e = {{"test", s.id},
                                {"role", s.held_out ? "held_out" : "fitted"},
                                {"status_before", s.status_before},
                                {"status_after", s.status_after},
                                {"gate_threshold", s.threshold}};
    e["before"] = s.before ? nlohmann::ordered_json(*s.before) : nlohmann::ordered_json(nullptr);
    e["after"] = s.after ? nlohmann::ordered_json(*s.after) : nlohmann::ordered_json(nullptr);
    scores.push_back(e);
  }
  j["scores"] = scores;
  j["warnings"] = f.warnings;
  nlohmann::ordered_json history = nlohmann::ordered_json::array();
  for (const auto& h : f.history) {
    history.push_back({h.iteration, h.cost, h.best_cost, h.evaluations, h.elapsed});
  }
  j["history_columns"] = {"iteration", "cost", "best_cost", "evaluations", "elapsed_s"};
  j["history"] = history;
  return j.dump(2) + "\n";
}

}  // namespace biofid::calibration
