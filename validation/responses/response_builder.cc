#include "validation/responses/response_builder.h"

#include <cmath>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "core/check.h"
#include "core/interpolate.h"
#include "validation/readers/dynasaur_reader.h"
#include "validation/readers/formats.h"
#include "validation/responses/rating_window.h"

namespace biofid::validation {
namespace {

namespace fs = std::filesystem;
using readers::ChannelTable;
using readers::RawChannel;

// Relative difference below which two unit factors are the same unit ("N*m" and "Nm").
constexpr double kSameUnit = 1e-12;

// The files of one test, each read once.
class TableCache {
 public:
  const ChannelTable& Get(const TermRecipe& term) {
    std::string key = term.format;
    for (const auto& f : term.files) key += "\n" + f.string();
    auto it = tables_.find(key);
    if (it != tables_.end()) return *it->second;
    for (const auto& f : term.files) {
      std::error_code ec;
      if (!fs::exists(f, ec)) {
        ThrowInputError({.file = f.string(),
                         .rule = "the result file does not exist",
                         .fix = "check `file:` (relative to the response set's folder)"});
      }
    }
    auto table = std::make_shared<ChannelTable>(
        term.files.size() == 1 ? readers::ReadChannels(term.files.front(), term.format)
                               : readers::ReadChannels(term.files, term.format));
    if (table->truncated) {
      std::vector<Diagnostic> d;
      for (const Diagnostic& w : table->warnings) d.push_back(w);
      d.push_back({.file = table->file,
                   .rule = "the file is cut short (a run that stopped early, or a copy cut "
                           "short): its responses are not rated",
                   .fix = "rate the complete output of a run that finished"});
      throw InputError(std::move(d));
    }
    return *tables_.emplace(key, std::move(table)).first->second;
  }

 private:
  std::map<std::string, std::shared_ptr<ChannelTable>> tables_;
};

// The SI factor of a file's unit text (empty: none stated), checked against the declared unit,
// the unit system and the channel's dimension.
double Factor(const std::string& stated,
              const std::string& declared,
              Dimension dimension,
              const double* system,     // the unit system's factor, or null without one
              const std::string& what,  // "values" or "time"
              const RawChannel& raw,
              std::vector<std::string>* warnings) {
  const std::string at = raw.where();
  bool none = stated.empty();
  if (!none) {
    const UnitParse file_unit = ParseUnit(stated, dimension);
    if (file_unit.ok()) {
      if (!declared.empty()) {
        const double d = ParseUnit(declared, dimension).unit->factor;  // checked on load
        if (std::abs(d - file_unit.unit->factor) > kSameUnit * std::abs(file_unit.unit->factor)) {
          ThrowInputError({.file = raw.file,
                           .line = raw.line,
                           .key = raw.label(),
                           .value = stated,
                           .rule = fmt::format("the file states its {} in '{}', the response "
                                               "set declares '{}'",
                                               what,
                                               stated,
                                               declared),
                           .fix = "declare the file's unit, or none"});
        }
      }
      return file_unit.unit->factor;
    }
    const UnitParse any = ParseUnit(stated);
    if (any.ok() && any.unit->dimension == Dimension::None() && !(dimension == Dimension::None())) {
      none = true;  // a length written as "dimensionless" (Dynasaur): the file states nothing
      warnings->push_back(fmt::format(
          "{}: {} states its {} as dimensionless ('{}'); read as {}",
          at,
          raw.label(),
          what,
          stated,
          !declared.empty() ? "'" + declared + "' (declared)" : "the set's unit system"));
    } else {
      ThrowInputError({.file = raw.file,
                       .line = raw.line,
                       .key = raw.label(),
                       .value = stated,
                       .rule = fmt::format("the file's unit for its {} is not a {}: {}",
                                           what,
                                           dimension.Name(),
                                           file_unit.error)});
    }
  }
  if (!declared.empty()) return ParseUnit(declared, dimension).unit->factor;
  if (system != nullptr) return *system;
  ThrowInputError({.file = raw.file,
                   .line = raw.line,
                   .key = raw.label(),
                   .rule = fmt::format("the file states no unit for its {}", what),
                   .fix = what == "time"
                              ? "declare `time_unit:` or the set's `units:`"
                              : "declare `unit:` for the channel or the set's `units:`"});
}

// A file's unit in core/units.h notation: Dynasaur states pint expressions ("kilogram *
// millimeter / millisecond ** 2"); one with a unit biofid does not know is kept as written (and
// then refused with the reason).
std::string Stated(const std::string& format, const std::string& unit) {
  if (format != "dynasaur" || unit.empty()) return unit;
  const std::string converted = readers::DynasaurUnit(unit);
  return converted.empty() ? unit : converted;
}

// `value` of (time, value) on `grid` (all of it inside the curve's span).
std::vector<double> OnGrid(const std::vector<double>& time,
                           const std::vector<double>& value,
                           const std::vector<double>& grid) {
  if (time == grid) return value;
  return InterpolateLinearOnGrid(time, value, grid);
}

// Cuts every signal to the span they share, on the first one's samples.
std::vector<double> SharedGrid(const std::vector<Signal>& parts, const std::string& what) {
  double t0 = parts.front().time.front(), t1 = parts.front().time.back();
  for (const Signal& p : parts) {
    t0 = std::max(t0, p.time.front());
    t1 = std::min(t1, p.time.back());
  }
  std::vector<double> grid;
  for (double t : parts.front().time) {
    if (t >= t0 && t <= t1) grid.push_back(t);
  }
  if (grid.size() < 2) {
    ThrowInputError({.rule = fmt::format("the {} share no time span (or less than two samples "
                                         "of it)",
                                         what)});
  }
  return grid;
}

class ChannelBuilder {
 public:
  ChannelBuilder(const ResponseSet& set, TableCache* cache, Responses* out)
      : set_(set), cache_(cache), out_(out) {}

  Signal Build(const ChannelRecipe& recipe, const std::string& name, Dimension dimension) {
    std::vector<Signal> terms;
    for (const TermRecipe& term : recipe.terms) terms.push_back(Term(recipe, term, dimension));
    Signal s{.name = name, .dimension = dimension, .time = {}, .value = {}};
    if (recipe.combine == ChannelRecipe::Combine::kOne) {
      s.time = std::move(terms.front().time);
      s.value = std::move(terms.front().value);
    } else {
      s.time = SharedGrid(terms, "terms");
      s.value.assign(s.time.size(), 0.0);
      for (size_t k = 0; k < terms.size(); ++k) {
        const std::vector<double> v = OnGrid(terms[k].time, terms[k].value, s.time);
        for (size_t i = 0; i < v.size(); ++i) {
          if (recipe.combine == ChannelRecipe::Combine::kDifference) {
            s.value[i] += k == 0 ? v[i] : -v[i];
          } else {
            s.value[i] += v[i] * v[i];
          }
        }
      }
      if (recipe.combine == ChannelRecipe::Combine::kResultant) {
        for (double& v : s.value) v = std::sqrt(v);
      }
    }
    for (double& v : s.value) v *= recipe.sign * recipe.scale;
    for (double& t : s.time) t += recipe.time_offset;
    return s;
  }

 private:
  // One term in SI: a component, or several projected on the direction.
  Signal Term(const ChannelRecipe& recipe, const TermRecipe& term, Dimension dimension) {
    const ChannelTable& table = cache_->Get(term);
    for (const Diagnostic& w : table.warnings) AddWarning(w.Format());
    std::vector<Signal> parts;
    for (const std::string& component : term.components) {
      const RawChannel& raw = table.Get(term.entity, component);
      out_->samples += static_cast<long>(raw.size());
      const double sys_time = set_.units ? set_.units->time : 0.0;
      const double sys_value = set_.units ? set_.units->FactorOf(dimension) : 0.0;
      const bool sys = set_.units.has_value();
      const std::string time_unit = Stated(term.format, raw.time_unit);
      const std::string value_unit = Stated(term.format, raw.unit);
      const double ft = Factor(time_unit,
                               recipe.time_unit,
                               Dimension::Time(),
                               sys ? &sys_time : nullptr,
                               "time",
                               raw,
                               &warnings_);
      const double fv = Factor(
          value_unit, term.unit, dimension, sys ? &sys_value : nullptr, "values", raw, &warnings_);
      Signal p{.name = raw.label(), .dimension = dimension, .time = raw.time, .value = raw.value};
      for (double& t : p.time) t *= ft;
      for (double& v : p.value) v *= fv;
      if (p.size() < 2) {
        ThrowInputError({.file = raw.file,
                         .line = raw.line,
                         .key = raw.label(),
                         .value = std::to_string(p.size()),
                         .rule = "a response needs at least two samples"});
      }
      parts.push_back(std::move(p));
    }
    for (const std::string& w : warnings_) AddWarning(w);
    warnings_.clear();
    if (term.direction.empty()) return std::move(parts.front());
    Signal s{.name = term.entity,
             .dimension = dimension,
             .time = SharedGrid(parts, "components"),
             .value = {}};
    s.value.assign(s.time.size(), 0.0);
    for (size_t k = 0; k < parts.size(); ++k) {
      const std::vector<double> v = OnGrid(parts[k].time, parts[k].value, s.time);
      for (size_t i = 0; i < v.size(); ++i) s.value[i] += term.direction[k] * v[i];
    }
    return s;
  }

  void AddWarning(const std::string& w) {
    for (const auto& known : out_->warnings) {
      if (known == w) return;
    }
    out_->warnings.push_back(w);
  }

  const ResponseSet& set_;
  TableCache* cache_;
  Responses* out_;
  std::vector<std::string> warnings_;
};

// The diagnostics of one channel on one line; those without a file are the rule alone.
std::string Message(const InputError& e) {
  std::string why;
  for (const Diagnostic& d : e.diagnostics()) {
    std::string one =
        d.file.empty() ? d.rule + (d.fix.empty() ? "" : " (" + d.fix + ")") : d.Format();
    why += (why.empty() ? "" : "; ") + one;
  }
  return why;
}

}  // namespace

Responses BuildResponses(const ResponseSet& set,
                         const LoadedTestCase& test,
                         std::vector<ChannelProblem>* problems) {
  Responses out;
  const TestRecipe* recipes = set.Find(test.spec.id);
  if (recipes == nullptr) {
    out.status = Responses::Status::kNotRun;
    out.reason =
        fmt::format("the response set {} has no responses for this test", set.file.string());
    return out;
  }
  TableCache cache;
  ChannelBuilder builder(set, &cache, &out);
  std::vector<std::string> errors;
  for (const Channel& c : test.spec.channels) {
    const auto dimension = Dimension::FromName(c.quantity);
    BIOFID_CHECK(dimension.has_value()) << "channel " << c.name << " of " << test.spec.id
                                        << ": the catalog loader checks the quantity";
    const auto it = recipes->channels.find(c.name);
    if (it == recipes->channels.end()) {
      // not rated (LoadResponseSet checks that every rated channel has a source): left out
      out.channels.push_back({.name = c.name, .dimension = *dimension, .time = {}, .value = {}});
      continue;
    }
    try {
      Signal s = builder.Build(it->second, c.name, *dimension);
      if (const std::string why = CheckCoverage(s, RatingWindows(test, c.name)); !why.empty()) {
        ThrowInputError({.rule = why,
                         .fix = "give the whole run (a run that stopped early cannot be rated "
                                "over the catalog's window)"});
      }
      out.channels.push_back(std::move(s));
    } catch (const InputError& e) {
      const std::string message = Message(e);
      errors.push_back(fmt::format("{}: {}", it->second.where(), message));
      if (problems)
        problems->push_back({.channel = c.name, .recipe = &it->second, .message = message});
      out.channels.push_back({.name = c.name, .dimension = *dimension, .time = {}, .value = {}});
    }
  }
  if (errors.empty()) {
    for (const CutOffCrossPlot& c : CheckCrossPlots(test, out.channels)) {
      const auto found = recipes->channels.find(c.channel);
      BIOFID_CHECK(found != recipes->channels.end())
          << c.channel << ": CheckCrossPlots names only channels built from a recipe";
      const ChannelRecipe& recipe = found->second;
      const std::string message = c.why +
                                  " (give the whole run: a run that stopped early "
                                  "cannot be rated over the corridor's part)";
      errors.push_back(fmt::format("{}: {}", recipe.where(), message));
      if (problems)
        problems->push_back({.channel = c.channel, .recipe = &recipe, .message = message});
    }
  }
  if (!errors.empty()) {
    out.status = Responses::Status::kErrored;
    out.reason = fmt::format("test {}: ", test.spec.id);
    for (size_t i = 0; i < errors.size(); ++i) out.reason += (i ? "; " : "") + errors[i];
    out.channels.clear();
  }
  return out;
}

}  // namespace biofid::validation
