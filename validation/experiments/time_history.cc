#include "validation/experiments/time_history.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/source_tree.h"
#include "corridors/data_file.h"
#include "validation/experiments/part_model.h"

namespace biofid::validation {

std::string TimeHistorySpec::Describe() const {
  if (file) return fmt::format("{} ({})", *file, curve.value_or("?"));
  return source.value_or("inline table");
}

double SampledHistory::At(double t) const {
  if (time.size() == 1 || !(t > time.front())) return value.front();
  if (!(t < time.back())) return value.back();
  const size_t i =
      static_cast<size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1;
  const double s = (t - time[i]) / (time[i + 1] - time[i]);
  return value[i] + s * (value[i + 1] - value[i]);
}

namespace {

std::optional<SampledHistory> FromTable(const HistoryTable& table,
                                        Dimension dimension,
                                        const ExperimentContext& context,
                                        const std::string& key,
                                        Diagnostics* diag) {
  bool ok = true;
  const UnitParse ux = ParseUnit(table.unit_x, Dimension::Time());
  const UnitParse uy = ParseUnit(table.unit_y, dimension);
  if (!ux.ok()) {
    diag->Add(SetupDiagnostic(context, key + ".table.unit_x", table.unit_x, ux.error));
    ok = false;
  }
  if (!uy.ok()) {
    diag->Add(SetupDiagnostic(context, key + ".table.unit_y", table.unit_y, uy.error));
    ok = false;
  }
  if (!ok) return std::nullopt;
  SampledHistory h;
  for (size_t i = 0; i < table.points.size(); ++i) {
    const auto& p = table.points[i];
    const std::string where = fmt::format("{}.table.points[{}]", key, i);
    if (p.size() != 2) {
      diag->Add(SetupDiagnostic(
          context, where, fmt::format("{} numbers", p.size()), "must be one [time, value] pair"));
      ok = false;
      continue;
    }
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
      diag->Add(SetupDiagnostic(
          context, where, fmt::format("[{}, {}]", p[0], p[1]), "must be finite numbers"));
      ok = false;
      continue;
    }
    const double t = p[0] * ux.unit->factor;
    if (!h.time.empty() && !(t > h.time.back())) {
      diag->Add(SetupDiagnostic(context,
                                where,
                                fmt::format("{} {}", p[0], table.unit_x),
                                "times must increase strictly"));
      ok = false;
      continue;
    }
    h.time.push_back(t);
    h.value.push_back(p[1] * uy.unit->factor);
  }
  if (!ok) return std::nullopt;
  return h;
}

}  // namespace

std::optional<SampledHistory> ReadTimeHistory(const TimeHistorySpec& spec,
                                              Dimension dimension,
                                              const ExperimentContext& context,
                                              const std::string& key,
                                              Diagnostics* diag) {
  if (spec.file.has_value() == spec.table.has_value()) {
    diag->Add(SetupDiagnostic(context,
                              key,
                              "",
                              "give either a data `file` with its `curve`, or a `table` with its "
                              "`source`",
                              "see docs/catalog-format.md, \"Time histories\""));
    return std::nullopt;
  }
  if (spec.table) {
    if (!spec.source) {
      diag->Add(SetupDiagnostic(context,
                                key + ".source",
                                "",
                                "a table needs the `source` of its numbers",
                                "say where they come from, e.g. \"idealised from ...\""));
      return std::nullopt;
    }
    return FromTable(*spec.table, dimension, context, key, diag);
  }
  if (!spec.curve) {
    diag->Add(SetupDiagnostic(context, key + ".curve", "", "a data file needs the curve to read"));
    return std::nullopt;
  }
  try {
    const auto data = corridors::LoadDataFile(ResolveDataPath(*spec.file, context.data_root));
    const Curve c = data.ReadCurve(*spec.curve, Dimension::Time(), dimension);
    if (c.x.empty()) {
      diag->Add(SetupDiagnostic(context, key + ".curve", *spec.curve, "the curve has no samples"));
      return std::nullopt;
    }
    return SampledHistory{.time = c.x, .value = c.y};
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) diag->Add(d);
    diag->Add(SetupDiagnostic(context,
                              key + ".file",
                              *spec.file,
                              "the time history cannot be read (see the messages above)"));
    return std::nullopt;
  }
}

}  // namespace biofid::validation
