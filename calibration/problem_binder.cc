#include "calibration/problem_binder.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "core/source_tree.h"
#include "core/yaml_locator.h"
#include "validation/ratings/rate.h"
#include "validation/runner/runner.h"

namespace biofid::calibration {
namespace {

using validation::LoadedTestCase;

std::string Index(size_t i) { return YamlIndex(i); }

std::vector<std::string> TestIds(const validation::Catalog& catalog) {
  std::vector<std::string> ids;
  for (const auto& t : catalog.tests) ids.push_back(t.spec.id);
  return ids;
}

const LoadedTestCase* FindTest(const validation::Catalog& catalog, const std::string& id) {
  for (const auto& t : catalog.tests) {
    if (t.spec.id == id) return &t;
  }
  return nullptr;
}

// The corridors a test's ratings use, in order of first use.
std::vector<std::string> RatedCorridors(const validation::TestCase& spec) {
  std::vector<std::string> out;
  for (const auto& r : spec.ratings) {
    if (std::find(out.begin(), out.end(), r.corridor) == out.end()) out.push_back(r.corridor);
  }
  return out;
}

class Binder {
 public:
  Binder(const ProblemFile& raw,
         const YAML::Node& root,
         const std::string& file,
         const validation::Catalog& catalog,
         Diagnostics* diag)
      : raw_(raw), at_(root, file), file_(file), catalog_(catalog), diag_(diag) {}

  Problem Bind() {
    Problem p;
    p.name = raw_.name;
    p.description = raw_.description;
    p.file = file_;
    p.seed = static_cast<unsigned>(raw_.seed);
    const auto model = catalog_.body_models.find(raw_.body_model);
    if (model == catalog_.body_models.end() || !model->second) {
      std::vector<std::string> names;
      for (const auto& [name, _] : catalog_.body_models) names.push_back(name);
      diag_->Add(at_.At({"body_model"},
                        "body_model",
                        raw_.body_model,
                        "no test of the catalog uses this body model",
                        fmt::format("body models in use: {}", fmt::join(names, ", "))));
      return p;
    }
    p.body_model = model->second.get();
    BindStart(&p);
    BindParameters(&p);
    BindObjective(&p);
    BindTests(&p);
    BindHeldOut(&p);
    BindOptimizer(&p);
    BindConstraints(&p);
    return p;
  }

 private:
  const solver::ParameterTable& table(const Problem& p) const { return p.body_model->parameters; }

  void BindStart(Problem* p) {
    p->start = table(*p).MakeDefaults();
    if (!raw_.start_from) return;
    const auto path = ResolveDataPath(*raw_.start_from);
    p->start_from = *raw_.start_from;
    try {
      const solver::ParameterSet set = solver::LoadParameterSet(path, table(*p));
      if (set.body_model != raw_.body_model) {
        diag_->Add(
            at_.At({"start_from"},
                   "start_from",
                   *raw_.start_from,
                   fmt::format("the parameter set is for body model '{}', the problem for '{}'",
                               set.body_model,
                               raw_.body_model)));
        return;
      }
      solver::ApplyParameterSet(table(*p), set, path.string(), &p->start);
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag_->Add(d);
    }
  }

  std::optional<double> Quantity(const std::vector<std::string>& where,
                                 const std::string& key,
                                 const std::string& text,
                                 Dimension dim) {
    const biofid::Quantity q = ParseQuantity(text, dim);
    if (!q.ok()) {
      diag_->Add(at_.At(where, key, text, q.error));
      return std::nullopt;
    }
    return q.si;
  }

  void BindParameters(Problem* p) {
    std::set<std::string> names;
    std::map<std::string, std::string> owner;  // path -> free parameter name
    const auto& t = table(*p);
    for (size_t i = 0; i < raw_.parameters.size(); ++i) {
      const ParameterFile& f = raw_.parameters[i];
      const std::vector<std::string> where = {"parameters", Index(i)};
      const std::string key = fmt::format("parameters[{}]", i);
      std::vector<std::string> paths;
      if (f.path && f.paths) {
        diag_->Add(at_.At(where, key, "", "give either 'path' or 'paths', not both"));
        continue;
      }
      if (f.path) paths = {*f.path};
      if (f.paths) paths = *f.paths;
      if (paths.empty()) {
        diag_->Add(at_.At(where,
                          key,
                          "",
                          "needs 'path' (or 'paths' for tied parameters)",
                          "e.g. path: thorax/stiffness"));
        continue;
      }
      FreeParameter fp;
      fp.name = f.name.value_or(paths.front());
      const bool ok = BindPaths(f, i, paths, t, &owner, &fp);
      if (!names.insert(fp.name).second) {
        diag_->Add(at_.At(where, key + ".name", fp.name, "is given twice"));
        continue;
      }
      if (!ok || fp.indices.empty() || !BindValues(f, i, *p, &fp)) continue;
      p->parameters.push_back(std::move(fp));
    }
  }

  // The model parameters a free parameter moves (one path, or tied paths of one dimension, each
  // moved by no other), with the declared bounds they share; false with a diagnostic.
  bool BindPaths(const ParameterFile& f,
                 size_t i,
                 const std::vector<std::string>& paths,
                 const solver::ParameterTable& t,
                 std::map<std::string, std::string>* owner,
                 FreeParameter* fp) {
    const std::string key = fmt::format("parameters[{}]", i);
    bool ok = true;
    for (size_t k = 0; k < paths.size(); ++k) {
      const std::string& path = paths[k];
      const std::vector<std::string> pwhere =
          f.path ? std::vector<std::string>{"parameters", Index(i), "path"}
                 : std::vector<std::string>{"parameters", Index(i), "paths", Index(k)};
      const std::string pkey = f.path ? key + ".path" : fmt::format("{}.paths[{}]", key, k);
      const int index = t.Find(path);
      if (index < 0) {
        const std::string guess = DidYouMean(path, t.paths());
        diag_->Add(at_.At(pwhere,
                          pkey,
                          path,
                          fmt::format("no such parameter in body model '{}'", raw_.body_model),
                          guess.empty()
                              ? "see `biofid simulate --list-parameters` or the model file"
                              : fmt::format("did you mean '{}'?", guess)));
        ok = false;
        continue;
      }
      if (const auto [it, fresh] = owner->emplace(path, fp->name); !fresh) {
        diag_->Add(at_.At(pwhere,
                          pkey,
                          path,
                          fmt::format("is already moved by free parameter '{}'", it->second),
                          "tie paths with one 'paths:' list instead"));
        ok = false;
        continue;
      }
      const solver::ParameterSpec& spec = t.spec(index);
      if (fp->indices.empty()) {
        fp->dimension = spec.dimension;
        fp->unit = spec.unit;
        fp->lower = spec.lower;
        fp->upper = spec.upper;
      } else if (!(spec.dimension == fp->dimension)) {
        diag_->Add(at_.At(pwhere,
                          pkey,
                          path,
                          fmt::format("is a {}, but '{}' is a {}: tied paths share one value",
                                      spec.dimension.Name(),
                                      paths.front(),
                                      fp->dimension.Name())));
        ok = false;
        continue;
      }
      fp->lower = std::max(fp->lower, spec.lower);
      fp->upper = std::min(fp->upper, spec.upper);
      fp->indices.push_back(index);
      fp->paths.push_back(path);
    }
    return ok;
  }

  // A free parameter's bounds (narrowing the declared ones), start value and prior; false with
  // a diagnostic.
  bool BindValues(const ParameterFile& f, size_t i, const Problem& p, FreeParameter* fp) {
    const std::vector<std::string> where = {"parameters", Index(i)};
    const std::string key = fmt::format("parameters[{}]", i);
    const double declared_lower = fp->lower, declared_upper = fp->upper;
    auto bound = [&](const std::optional<std::string>& text, const char* name, double* value) {
      if (!text) return;
      const auto v =
          Quantity({"parameters", Index(i), name}, key + "." + name, *text, fp->dimension);
      if (!v) return;
      if (*v < declared_lower || *v > declared_upper) {
        diag_->Add(at_.At({"parameters", Index(i), name},
                          key + "." + name,
                          *text,
                          fmt::format("lies outside the declared bounds [{}, {}] {} of {}",
                                      declared_lower,
                                      declared_upper,
                                      fp->dimension.SiUnit(),
                                      fmt::join(fp->paths, ", ")),
                          "a calibration may narrow the declared bounds, not widen them"));
        return;
      }
      *value = *v;
    };
    bound(f.lower, "lower", &fp->lower);
    bound(f.upper, "upper", &fp->upper);
    if (!(fp->lower < fp->upper)) {
      diag_->Add(at_.At(where,
                        key,
                        "",
                        fmt::format("lower bound {} must be below the upper bound {} {}",
                                    fp->lower,
                                    fp->upper,
                                    fp->dimension.SiUnit())));
      return false;
    }
    fp->initial = p.start[static_cast<size_t>(fp->indices.front())];
    if (f.initial) {
      if (const auto v = Quantity(
              {"parameters", Index(i), "initial"}, key + ".initial", *f.initial, fp->dimension)) {
        fp->initial = *v;
      }
    }
    if (fp->initial < fp->lower || fp->initial > fp->upper) {
      diag_->Add(
          at_.At(f.initial ? std::vector<std::string>{"parameters", Index(i), "initial"} : where,
                 key + ".initial",
                 fmt::format("{} {}", fp->initial, fp->dimension.SiUnit()),
                 fmt::format("the start value lies outside the bounds [{}, {}] {}",
                             fp->lower,
                             fp->upper,
                             fp->dimension.SiUnit()),
                 "give 'initial:' inside the bounds"));
      return false;
    }
    fp->scale = std::abs(fp->initial) > 0 ? std::abs(fp->initial) : fp->upper - fp->lower;
    if (f.prior) {
      const auto mean = Quantity({"parameters", Index(i), "prior", "mean"},
                                 key + ".prior.mean",
                                 f.prior->mean,
                                 fp->dimension);
      const auto sd = Quantity(
          {"parameters", Index(i), "prior", "sd"}, key + ".prior.sd", f.prior->sd, fp->dimension);
      if (sd && !(*sd > 0)) {
        diag_->Add(at_.At({"parameters", Index(i), "prior", "sd"},
                          key + ".prior.sd",
                          f.prior->sd,
                          "must be > 0"));
      } else if (mean && sd) {
        fp->prior_mean = *mean;
        fp->prior_sd = *sd;
      }
    }
    return true;
  }

  void BindObjective(Problem* p) {
    const ObjectiveFile& o = raw_.objective;
    p->objective = o.kind == "score"  ? ObjectiveKind::kScore
                   : o.kind == "peak" ? ObjectiveKind::kPeak
                                      : ObjectiveKind::kLeastSquares;
    p->terms = {.kind = o.kind == "peak" ? TermKind::kPeak : TermKind::kCorridor,
                .points = o.points,
                .inner_band = o.inner_band};
    if (o.score && p->objective != ObjectiveKind::kScore) {
      diag_->Add(at_.At({"objective", "score"},
                        "objective.score",
                        "",
                        fmt::format("is for kind: score, the objective is {}", o.kind)));
    }
    if (o.score) p->score = *o.score;
    if (p->objective == ObjectiveKind::kScore && p->score.method != "catalog") {
      validation::OptionMap options(p->score.options.begin(), p->score.options.end());
      Diagnostics rating;
      validation::CheckRatingOptions(
          p->score.method, options, file_ + ": objective.score", &rating);
      for (const auto& d : rating.items()) {
        Diagnostic located = at_.At(
            {"objective", "score", "options"}, "objective.score.options", d.value, d.rule, d.fix);
        if (!d.key.empty()) located.key += " " + d.key;
        diag_->Add(located);
      }
    }
  }

  void BindTests(Problem* p) {
    std::set<std::string> seen;
    for (size_t i = 0; i < raw_.tests.size(); ++i) {
      const TestUseFile& u = raw_.tests[i];
      const std::string key = fmt::format("tests[{}]", i);
      const LoadedTestCase* t = CheckedTest(u, i, &seen);
      if (!t) continue;
      CheckChannels(u, *t, i);
      TestUse use{.test = t, .weight = u.weight, .corridors = {}};
      std::vector<std::pair<CorridorUseFile, std::vector<std::string>>> wanted;
      if (u.corridors) {
        for (size_t k = 0; k < u.corridors->size(); ++k) {
          wanted.push_back({(*u.corridors)[k], {"tests", Index(i), "corridors", Index(k), "id"}});
        }
      } else {
        for (const auto& id : RatedCorridors(t->spec))
          wanted.push_back({{.id = id, .weight = 1.0}, {"tests", Index(i)}});
      }
      const size_t errors_before = diag_->size();
      for (const auto& [c, cwhere] : wanted) {
        if (auto bound = BindCorridor(c, cwhere, key + ".corridors." + c.id, u, *t, *p))
          use.corridors.push_back(std::move(*bound));
      }
      if (diag_->size() > errors_before) continue;  // reported above
      if (use.corridors.empty() && p->objective != ObjectiveKind::kScore) {
        diag_->Add(at_.At({"tests", Index(i)},
                          key,
                          u.test,
                          "no corridor of this test enters the objective",
                          "list corridors with data, or select other channels"));
        continue;
      }
      p->tests.push_back(std::move(use));
    }
  }

  // The catalog test tests[i] names, when it exists, is named once, runs on the problem's body
  // model and asks for no processing the objective cannot apply; else a diagnostic and none.
  const LoadedTestCase* CheckedTest(const TestUseFile& u, size_t i, std::set<std::string>* seen) {
    const std::string key = fmt::format("tests[{}]", i);
    const std::vector<std::string> at_test = {"tests", Index(i), "test"};
    const LoadedTestCase* t = FindTest(catalog_, u.test);
    if (!t) {
      const std::string guess = DidYouMean(u.test, TestIds(catalog_));
      diag_->Add(
          at_.At(at_test,
                 key + ".test",
                 u.test,
                 "no such test in the catalog",
                 guess.empty() ? "see `biofid list`" : fmt::format("did you mean '{}'?", guess)));
      return nullptr;
    }
    if (!seen->insert(u.test).second) {
      diag_->Add(at_.At(at_test, key + ".test", u.test, "is given twice"));
      return nullptr;
    }
    if (t->spec.model.body_model != raw_.body_model) {
      diag_->Add(at_.At(at_test,
                        key + ".test",
                        u.test,
                        fmt::format("runs on body model '{}', the problem moves '{}'",
                                    t->spec.model.body_model,
                                    raw_.body_model)));
      return nullptr;
    }
    if (t->spec.processing.cfc) {
      diag_->Add(
          at_.At(at_test,
                 key + ".test",
                 u.test,
                 fmt::format("asks for CFC {} filtering, which the differentiable processing "
                             "(calibration/differentiable_processing.h) does not apply",
                             *t->spec.processing.cfc),
                 "see docs/calibration.md, 'Processing'"));
      return nullptr;
    }
    return t;
  }

  // Every channel tests[i] selects is one of the test's.
  void CheckChannels(const TestUseFile& u, const LoadedTestCase& t, size_t i) {
    if (!u.channels) return;
    for (size_t k = 0; k < u.channels->size(); ++k) {
      if (t.FindChannel((*u.channels)[k])) continue;
      std::vector<std::string> names;
      for (const auto& c : t.spec.channels) names.push_back(c.name);
      diag_->Add(at_.At({"tests", Index(i), "channels", Index(k)},
                        fmt::format("tests[{}].channels[{}]", i, k),
                        (*u.channels)[k],
                        fmt::format("test '{}' has no such channel", u.test),
                        fmt::format("channels: {}", fmt::join(names, ", "))));
    }
  }

  // One corridor of a test as a term of the objective; none when it is not among the selected
  // channels or cannot enter (then with a diagnostic at `cwhere`).
  std::optional<CorridorUse> BindCorridor(const CorridorUseFile& c,
                                          const std::vector<std::string>& cwhere,
                                          const std::string& ckey,
                                          const TestUseFile& u,
                                          const LoadedTestCase& t,
                                          const Problem& p) {
    const auto spec = std::find_if(t.spec.corridors.begin(),
                                   t.spec.corridors.end(),
                                   [&](const validation::CorridorSpec& s) { return s.id == c.id; });
    if (spec == t.spec.corridors.end()) {
      std::vector<std::string> ids;
      for (const auto& s : t.spec.corridors) ids.push_back(s.id);
      const std::string guess = DidYouMean(c.id, ids);
      diag_->Add(at_.At(cwhere,
                        ckey,
                        c.id,
                        fmt::format("test '{}' has no such corridor", u.test),
                        guess.empty() ? fmt::format("corridors: {}", fmt::join(ids, ", "))
                                      : fmt::format("did you mean '{}'?", guess)));
      return std::nullopt;
    }
    if (u.channels &&
        std::find(u.channels->begin(), u.channels->end(), spec->y) == u.channels->end()) {
      return std::nullopt;  // a channel the problem did not select
    }
    const validation::LoadedCorridor* loaded = t.FindCorridor(c.id);
    if (!loaded || !loaded->corridor) {
      diag_->Add(at_.At(cwhere,
                        ckey,
                        c.id,
                        "has no data to calibrate against",
                        loaded ? loaded->unavailable : ""));
      return std::nullopt;
    }
    TermOptions terms = p.terms;
    if (c.residuals) {
      if (p.objective == ObjectiveKind::kScore) {
        std::vector<std::string> rwhere = cwhere;
        rwhere.back() = "residuals";
        diag_->Add(at_.At(rwhere,
                          ckey + ".residuals",
                          *c.residuals,
                          "is for least-squares objectives, the objective is a score",
                          "remove residuals:, or use objective.kind: corridor_least_squares"));
        return std::nullopt;
      }
      terms.kind = *c.residuals == "peak" ? TermKind::kPeak : TermKind::kCorridor;
    }
    if (t.time_origin && p.objective != ObjectiveKind::kScore && terms.kind != TermKind::kPeak) {
      // the runner moves t = 0 to the onset (processing.time_origin); the differentiable
      // processing does not, so only a peak, which does not depend on t = 0, can enter
      diag_->Add(at_.At(cwhere,
                        ckey,
                        c.id,
                        fmt::format("test '{}' declares processing.time_origin, which the "
                                    "differentiable processing does not apply",
                                    u.test),
                        "use residuals: peak for this corridor"));
      return std::nullopt;
    }
    if (p.objective != ObjectiveKind::kScore) {
      try {
        CorridorTerm probe(*loaded->corridor, spec->x, spec->y, terms);
      } catch (const std::invalid_argument& e) {
        diag_->Add(at_.At(
            cwhere,
            ckey,
            c.id,
            fmt::format("cannot enter the {} objective: {}", raw_.objective.kind, e.what())));
        return std::nullopt;
      }
    }
    return CorridorUse{.id = c.id,
                       .corridor = &*loaded->corridor,
                       .x = spec->x,
                       .y = spec->y,
                       .weight = c.weight,
                       .kind = terms.kind};
  }

  void BindHeldOut(Problem* p) {
    for (size_t i = 0; i < raw_.held_out.size(); ++i) {
      const std::string& glob = raw_.held_out[i];
      const std::string key = fmt::format("held_out[{}]", i);
      // a pattern ("*", "kent*") holds out what it matches that is not fitted, on this body
      // model; a plain id must not name a fitted test
      const bool pattern = glob.find_first_of("*?") != std::string::npos;
      int matched = 0;
      for (const auto& t : catalog_.tests) {
        if (!validation::GlobMatch(glob, t.spec.id)) continue;
        ++matched;
        const bool fitted = std::any_of(
            p->tests.begin(), p->tests.end(), [&](const TestUse& u) { return u.test == &t; });
        if (fitted && !pattern) {
          diag_->Add(at_.At({"held_out", Index(i)},
                            key,
                            t.spec.id,
                            "is both fitted (tests:) and held out",
                            "a held-out test must not be fitted"));
          continue;
        }
        if (fitted || t.spec.model.body_model != raw_.body_model) continue;
        if (std::find(p->held_out.begin(), p->held_out.end(), &t) == p->held_out.end()) {
          p->held_out.push_back(&t);
        }
      }
      if (matched == 0) {
        const std::string guess = DidYouMean(glob, TestIds(catalog_));
        diag_->Add(
            at_.At({"held_out", Index(i)},
                   key,
                   glob,
                   "matches no test in the catalog",
                   guess.empty() ? "see `biofid list`" : fmt::format("did you mean '{}'?", guess)));
      }
    }
  }

  void BindOptimizer(Problem* p) {
    const OptimizerFile& o = raw_.optimizer;
    p->backend = o.backend;
    if (o.ceres) p->ceres = *o.ceres;
    if (o.nlopt) p->nlopt = *o.nlopt;
    if (o.backend == "ceres" && o.nlopt) {
      diag_->Add(at_.At({"optimizer", "nlopt"},
                        "optimizer.nlopt",
                        "",
                        "is given but the back end is ceres",
                        "set backend: nlopt, or remove the nlopt options"));
    }
    if (o.backend == "nlopt" && o.ceres) {
      diag_->Add(at_.At({"optimizer", "ceres"},
                        "optimizer.ceres",
                        "",
                        "is given but the back end is nlopt",
                        "set backend: ceres, or remove the ceres options"));
    }
    if (o.backend == "ceres" && p->objective == ObjectiveKind::kScore) {
      diag_->Add(at_.At({"objective", "kind"},
                        "objective.kind",
                        "score",
                        "a rating score is not smooth: Ceres cannot minimise it",
                        "use optimizer.backend: nlopt, or objective.kind: corridor_least_squares"));
    }
  }

  void BindConstraints(Problem* p) {
    if (raw_.constraints.empty()) return;
    if (p->backend != "nlopt" ||
        (p->nlopt.algorithm != "cobyla" && p->nlopt.algorithm != "isres")) {
      diag_->Add(at_.At({"constraints"},
                        "constraints",
                        "",
                        fmt::format("the {} back end{} cannot take constraints",
                                    p->backend,
                                    p->backend == "nlopt" ? " with " + p->nlopt.algorithm : ""),
                        "use optimizer: {backend: nlopt, nlopt: {algorithm: cobyla}} or isres"));
      return;
    }
    auto find = [&](const std::string& name) {
      for (size_t k = 0; k < p->parameters.size(); ++k) {
        if (p->parameters[k].name == name) return static_cast<int>(k);
      }
      return -1;
    };
    for (size_t i = 0; i < raw_.constraints.size(); ++i) {
      const ConstraintFile& c = raw_.constraints[i];
      const int a = find(c.lhs), b = find(c.rhs);
      std::vector<std::string> names;
      for (const auto& f : p->parameters) names.push_back(f.name);
      for (const auto& [side, idx, text] :
           {std::tuple{"lhs", a, c.lhs}, std::tuple{"rhs", b, c.rhs}}) {
        if (idx >= 0) continue;
        const std::string guess = DidYouMean(text, names);
        diag_->Add(at_.At({"constraints", Index(i), side},
                          fmt::format("constraints[{}].{}", i, side),
                          text,
                          "is not a free parameter of the problem",
                          guess.empty() ? fmt::format("free parameters: {}", fmt::join(names, ", "))
                                        : fmt::format("did you mean '{}'?", guess)));
      }
      if (a < 0 || b < 0) continue;
      if (!(p->parameters[static_cast<size_t>(a)].dimension ==
            p->parameters[static_cast<size_t>(b)].dimension)) {
        diag_->Add(at_.At({"constraints", Index(i)},
                          fmt::format("constraints[{}]", i),
                          "",
                          "compares parameters of different dimensions"));
        continue;
      }
      p->constraints.push_back({.lhs = a, .factor = c.factor, .rhs = b});
    }
  }

  const ProblemFile& raw_;
  YamlLocator at_;
  std::string file_;
  const validation::Catalog& catalog_;
  Diagnostics* diag_;
};

}  // namespace

Problem BindProblem(const ProblemFile& raw,
                    const YAML::Node& root,
                    const std::string& file,
                    const validation::Catalog& catalog,
                    Diagnostics* diag) {
  return Binder(raw, root, file, catalog, diag).Bind();
}

}  // namespace biofid::calibration
