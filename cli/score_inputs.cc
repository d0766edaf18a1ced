#include "cli/score_inputs.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "core/csv.h"
#include "core/diagnostics.h"
#include "core/units.h"
#include "corridors/data_file.h"
#include "validation/readers/csv_reader.h"
#include "validation/readers/formats.h"

namespace biofid::cli {
namespace {

std::optional<Dimension> QuantityOf(const std::string& name, const char* option) {
  if (name.empty()) return std::nullopt;
  const auto d = Dimension::FromName(name);
  if (!d) {
    ThrowInputError({.key = option,
                     .value = name,
                     .rule = "unknown quantity name",
                     .fix = "e.g. force, acceleration, length, moment"});
  }
  return d;
}

// The unit a column's values are in: its own, else the option's, else SI of `expected`.
Unit UnitOf(const std::string& file,
            int line,
            const std::string& column,
            const std::string& own,
            const std::string& fallback,
            std::optional<Dimension> expected) {
  const std::string text = own.empty() ? fallback : own;
  if (text.empty()) return Unit{1.0, expected.value_or(Dimension::None())};
  const UnitParse u = ParseUnit(text, expected);
  if (!u.ok()) {
    ThrowInputError({.file = file, .line = line, .key = column, .value = text, .rule = u.error});
  }
  return *u.unit;
}

// Every data row within the header's columns: a wider row has values no column names (a
// trailing separator is no value). Files without a header row are not checked.
void RequireRowsWithinHeader(const std::string& file) {
  const CsvTable t = ReadCsv(file, {.header_rows = kDetectHeader});
  if (t.header.empty()) return;
  const size_t named = t.header[0].size();
  Diagnostics diag;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    size_t used = t.rows[r].size();
    while (used > 0 && t.rows[r][used - 1].empty()) --used;
    if (used > named) {
      diag.Add({.file = file,
                .line = t.row_line[r],
                .column = static_cast<int>(named) + 1,
                .key = fmt::format("column {}", named + 1),
                .value = t.rows[r][named],
                .rule = fmt::format(
                    "the row has {} values but the header names {} columns", used, named),
                .fix = "give every column a header cell, e.g. 'time,value'"});
    }
  }
  diag.ThrowIfAny();
}

struct NamedCurve {
  Curve curve;
  std::string name;
};

// Time histories of a plain CSV through the readers' CSV reader, in SI.
std::vector<NamedCurve> TimeHistories(const std::string& file, const ScoreInputOptions& o) {
  RequireRowsWithinHeader(file);
  const readers::ChannelTable table = readers::ReadChannels(file, "csv");
  const auto quantity = QuantityOf(o.quantity, "--quantity");
  std::vector<NamedCurve> out;
  for (const readers::RawChannel& c : table.channels) {
    const Unit tu =
        UnitOf(file, c.line, c.label() + " (time)", c.time_unit, o.time_unit, Dimension::Time());
    const Unit vu = UnitOf(file, c.line, c.label(), c.unit, o.value_unit, quantity);
    Curve k{.name = c.label(), .x_dimension = Dimension::Time(), .y_dimension = vu.dimension};
    for (double t : c.time) k.x.push_back(t * tu.factor);
    for (double v : c.value) k.y.push_back(v * vu.factor);
    out.push_back({std::move(k), c.label()});
  }
  return out;
}

// (x, y) column pairs of a plain CSV, named by the y column's header (or "curve N").
std::vector<NamedCurve> XyPairs(const std::string& file, const ScoreInputOptions& o) {
  RequireRowsWithinHeader(file);
  const CsvTable t = ReadCsv(file, {.header_rows = kDetectHeader});
  Diagnostics diag;
  const auto columns = NumericColumns(t, &diag);
  diag.ThrowIfAny();
  if (columns.size() < 2 || columns.size() % 2 != 0) {
    ThrowInputError(
        {.file = file,
         .line = t.row_line.empty() ? 0 : t.row_line.front(),
         .rule = fmt::format("has {} columns; x-y curves are (x, y) column pairs", columns.size()),
         .fix = "write x,y (or x_lower,lower,x_upper,upper) columns"});
  }
  const auto x_quantity = QuantityOf(o.x_quantity, "--x-quantity");
  const auto y_quantity = QuantityOf(o.quantity, "--quantity");
  std::vector<NamedCurve> out;
  for (size_t c = 0; c + 1 < columns.size(); c += 2) {
    auto head = [&](size_t k) {
      return t.header.empty() || k >= t.header[0].size()
                 ? std::pair<std::string, std::string>{"", ""}
                 : readers::SplitNameAndUnit(t.header[0][k]);
    };
    const auto [x_name, x_unit] = head(c);
    const auto [y_name, y_unit] = head(c + 1);
    const int line = t.row_line.empty() ? 0 : t.row_line.front();
    const Unit xu =
        UnitOf(file, line, fmt::format("column {}", c + 1), x_unit, o.x_unit, x_quantity);
    const Unit yu =
        UnitOf(file, line, fmt::format("column {}", c + 2), y_unit, o.y_unit, y_quantity);
    if (columns[c].size() != columns[c + 1].size()) {
      ThrowInputError({.file = file,
                       .column = static_cast<int>(c + 2),
                       .rule = fmt::format("x has {} values but y has {}: a point needs both",
                                           columns[c].size(),
                                           columns[c + 1].size())});
    }
    const std::string name = !y_name.empty() ? y_name : fmt::format("curve {}", c / 2 + 1);
    Curve k{.name = name, .x_dimension = xu.dimension, .y_dimension = yu.dimension};
    for (double v : columns[c]) k.x.push_back(v * xu.factor);
    for (double v : columns[c + 1]) k.y.push_back(v * yu.factor);
    out.push_back({std::move(k), name});
  }
  return out;
}

// The curves of a corridor data file with its sidecar, in SI, as the catalog reads them.
std::vector<NamedCurve> DataFileCurves(const std::string& file, const ScoreInputOptions& o) {
  const corridors::DataFile data = corridors::LoadDataFile(file);
  std::vector<std::string> names = data.CurveNames();
  std::vector<std::string> wanted;
  for (const std::string* n : {&o.lower, &o.upper, &o.mean}) {
    if (!n->empty()) wanted.push_back(*n);
  }
  wanted.insert(wanted.end(), o.specimens.begin(), o.specimens.end());
  if (!wanted.empty()) names = wanted;
  std::vector<NamedCurve> out;
  for (const std::string& name : names) {
    const corridors::DataFile::Units u = data.UnitsOf(name);
    const UnitParse xu = ParseUnit(u.x), yu = ParseUnit(u.y);
    if (!xu.ok() || !yu.ok()) {
      ThrowInputError({.file = corridors::ProvenancePath(file).string(),
                       .key = name,
                       .value = xu.ok() ? u.y : u.x,
                       .rule = xu.ok() ? yu.error : xu.error});
    }
    const Dimension x = o.xy ? xu.unit->dimension : Dimension::Time();
    out.push_back({data.ReadCurve(name, x, yu.unit->dimension), name});
  }
  return out;
}

const NamedCurve* Named(const std::vector<NamedCurve>& curves, const std::string& name) {
  for (const auto& c : curves) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const Curve& Require(const std::vector<NamedCurve>& curves,
                     const std::string& name,
                     const std::string& file,
                     const char* option) {
  if (const NamedCurve* c = Named(curves, name)) return c->curve;
  std::vector<std::string> names;
  for (const auto& c : curves) names.push_back(c.name);
  const std::string guess = DidYouMean(name, names);
  ThrowInputError({.file = file,
                   .key = option,
                   .value = name,
                   .rule = "no curve of that name in the reference",
                   .fix = guess.empty() ? fmt::format("curves: {}", fmt::join(names, ", "))
                                        : fmt::format("did you mean '{}'?", guess)});
}

}  // namespace

ScoreReference ReadScoreReference(const std::string& file, const ScoreInputOptions& o) {
  std::error_code ec;
  const bool sidecar = std::filesystem::exists(corridors::ProvenancePath(file), ec);
  std::vector<NamedCurve> curves = sidecar ? DataFileCurves(file, o)
                                   : o.xy  ? XyPairs(file, o)
                                           : TimeHistories(file, o);
  if (curves.empty()) ThrowInputError({.file = file, .rule = "holds no curve to rate against"});
  for (const auto& c : curves) {
    if (c.curve.size() < 2) {
      ThrowInputError(
          {.file = file,
           .key = c.name,
           .rule = fmt::format("has {} sample(s); a reference needs at least 2", c.curve.size())});
    }
  }
  ScoreReference r;
  const Dimension y_dim = curves.front().curve.y_dimension;
  const Dimension x_dim = curves.front().curve.x_dimension;
  for (const auto& c : curves) {
    if (!(c.curve.y_dimension == y_dim) || !(c.curve.x_dimension == x_dim)) {
      ThrowInputError({.file = file,
                       .key = c.name,
                       .value = c.curve.y_dimension.Name(),
                       .rule = fmt::format("mismatched units: '{}' is a {} but '{}' a {}",
                                           c.name,
                                           c.curve.y_dimension.Name(),
                                           curves.front().name,
                                           y_dim.Name())});
    }
  }
  validation::LoadedCorridor lc{.id = std::filesystem::path(file).filename().string(),
                                .kind = {},
                                .corridor = {},
                                .specimens = {},
                                .construction = {},
                                .unavailable = {},
                                .provenance = {},
                                .data_file = file,
                                .transformations = {}};
  corridors::Corridor k{.id = lc.id, .x_dimension = x_dim, .y_dimension = y_dim, .shape = {}};
  const bool named_band = !o.lower.empty() || !o.upper.empty();
  const bool auto_band =
      !named_band && o.specimens.empty() && Named(curves, "lower") && Named(curves, "upper");
  if (named_band || auto_band) {
    const std::string lo = named_band ? o.lower : "lower", up = named_band ? o.upper : "upper";
    if (lo.empty() || up.empty()) {
      ThrowInputError({.key = lo.empty() ? "--lower" : "--upper",
                       .rule = "a band needs both --lower and --upper"});
    }
    const std::string mean =
        !o.mean.empty() ? o.mean : (auto_band && Named(curves, "mean") ? "mean" : "");
    std::optional<Curve> m;
    if (!mean.empty()) m = Require(curves, mean, file, "--mean");
    const Curve& lower = Require(curves, lo, file, "--lower");
    const Curve& upper = Require(curves, up, file, "--upper");
    if (o.xy) {
      k.shape = corridors::XyBand{.lower = lower, .upper = upper, .mean = m};
      lc.kind = "xy_band";
    } else {
      k.shape = corridors::TimeBand{.lower = lower, .upper = upper, .mean = m};
      lc.kind = "time_band";
    }
    r.description = fmt::format("the {} of {} ({}, {}{})",
                                o.xy ? "x-y band" : "time band",
                                file,
                                lo,
                                up,
                                mean.empty() ? "" : ", mean " + mean);
    lc.corridor = std::move(k);
    r.corridor = std::move(lc);
    return r;
  }
  std::vector<const Curve*> chosen;
  if (!o.specimens.empty()) {
    for (const auto& s : o.specimens) chosen.push_back(&Require(curves, s, file, "--specimens"));
  } else {
    for (const auto& c : curves) chosen.push_back(&c.curve);
  }
  if (chosen.size() == 1 && !o.xy) {
    const Curve& c = *chosen.front();
    r.signal = Signal{.name = file, .dimension = y_dim, .time = c.x, .value = c.y};
    r.description = fmt::format("the reference curve of {}", file);
    return r;
  }
  corridors::SpecimenSet set{.curves = {}, .time_history = !o.xy};
  for (const Curve* c : chosen) set.curves.push_back(*c);
  k.shape = std::move(set);
  lc.kind = "specimens";
  lc.corridor = std::move(k);
  r.description = fmt::format("{} specimens of {}", chosen.size(), file);
  r.corridor = std::move(lc);
  return r;
}

ScoreCandidate ReadScoreCandidate(const std::string& file, const ScoreInputOptions& o) {
  ScoreCandidate c;
  if (o.xy) {
    // (time, x, y) through the readers; (x, y) as points in order
    const CsvTable probe = ReadCsv(file, {.header_rows = kDetectHeader});
    const bool timed = probe.num_columns() == 3;
    if (!timed) {
      const std::vector<NamedCurve> xy = XyPairs(file, o);
      if (xy.size() != 1) {
        ThrowInputError({.file = file,
                         .rule = fmt::format("an x-y candidate has (time, x, y) or (x, y) "
                                             "columns; this file holds {} curves",
                                             xy.size())});
      }
      const Curve& k = xy.front().curve;
      std::vector<double> index(k.size());
      for (size_t i = 0; i < k.size(); ++i) index[i] = static_cast<double>(i);
      c.x = Signal{.name = "x", .dimension = k.x_dimension, .time = index, .value = k.x};
      c.y = Signal{.name = "y", .dimension = k.y_dimension, .time = index, .value = k.y};
      c.has_time = false;
      return c;
    }
    const readers::ChannelTable table = readers::ReadChannels(file, "csv");
    if (table.channels.size() != 2) {
      ThrowInputError({.file = file,
                       .rule = fmt::format("an x-y candidate with time has 2 value columns (x, "
                                           "y), this one {}",
                                           table.channels.size())});
    }
    const auto x_quantity = QuantityOf(o.x_quantity, "--x-quantity");
    const auto y_quantity = QuantityOf(o.quantity, "--quantity");
    for (size_t i = 0; i < 2; ++i) {
      const readers::RawChannel& raw = table.channels[i];
      const Unit tu = UnitOf(file, raw.line, "time", raw.time_unit, o.time_unit, Dimension::Time());
      const Unit vu = UnitOf(file,
                             raw.line,
                             raw.label(),
                             raw.unit,
                             i == 0 ? o.x_unit : o.y_unit,
                             i == 0 ? x_quantity : y_quantity);
      Signal s{.name = i == 0 ? "x" : "y", .dimension = vu.dimension, .time = {}, .value = {}};
      for (double t : raw.time) s.time.push_back(t * tu.factor);
      for (double v : raw.value) s.value.push_back(v * vu.factor);
      if (i == 0) {
        c.x = std::move(s);
      } else {
        c.y = std::move(s);
      }
    }
    if (c.x->size() != c.y.size()) {
      ThrowInputError(
          {.file = file,
           .rule = fmt::format(
               "x has {} values but y has {}: a point needs both", c.x->size(), c.y.size())});
    }
    return c;
  }
  const std::vector<NamedCurve> curves = TimeHistories(file, o);
  if (curves.size() != 1) {
    ThrowInputError(
        {.file = file,
         .line = 1,
         .rule = fmt::format("the candidate must have exactly one value column, it has {}",
                             curves.size())});
  }
  const Curve& k = curves.front().curve;
  c.y = Signal{.name = file, .dimension = k.y_dimension, .time = k.x, .value = k.y};
  return c;
}

}  // namespace biofid::cli
