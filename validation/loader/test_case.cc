#include "validation/loader/test_case.h"

#include <fmt/format.h>

#include "core/field.h"
#include "core/schema_archive.h"
#include "core/yaml_archive.h"

namespace biofid::validation {

const std::vector<std::string>& InjuryCriteria() {
  static const std::vector<std::string> names = {"hic15",
                                                 "hic36",
                                                 "clip3ms",
                                                 "bric",
                                                 "chest_deflection",
                                                 "vc",
                                                 "nij",
                                                 "neck_elongation",
                                                 "rti",
                                                 "tibia_index",
                                                 "femur_force",
                                                 "knee"};
  return names;
}

const std::vector<std::string>& BodyRegions() {
  static const std::vector<std::string> regions = {"head",
                                                   "neck",
                                                   "thorax",
                                                   "abdomen",
                                                   "pelvis",
                                                   "upper_extremity",
                                                   "lower_extremity",
                                                   "whole_body"};
  return regions;
}

template <class A>
void Citation::Serialize(A* a) {
  a->Visit("authors", &authors, {.doc = "authors as 'Surname I.'", .non_empty = true});
  a->Visit("year", &year, {.doc = "year of publication", .ge = 1900, .le = 2100});
  a->Visit("title", &title, {.doc = "title of the publication", .non_empty = true});
  a->Visit(
      "venue", &venue, {.doc = "journal or proceedings with volume and pages", .non_empty = true});
  a->Visit("doi", &doi, {.doc = "DOI, where one exists", .pattern = "10\\.[0-9]{4,9}/\\S+"});
  a->Visit("url", &url, {.doc = "address of the publication, where there is no DOI"});
}

template <class A>
void Anthropometry::Serialize(A* a) {
  a->Visit("reference",
           &reference,
           {.doc = "what the responses represent, e.g. 'AM50 (scaled)' or 'as tested'",
            .non_empty = true});
  a->Visit("mass", &mass, {.doc = "mean body mass", .unit = Dimension::Mass(), .gt = 0.0});
  a->Visit("stature", &stature, {.doc = "mean stature", .unit = Dimension::Length(), .gt = 0.0});
  a->Visit("age", &age, {.doc = "age range or mean"});
  a->Visit("sex", &sex, {.doc = "sex of the subjects, e.g. '8 M, 7 F'"});
}

template <class A>
void Subjects::Serialize(A* a) {
  a->Visit("type",
           &type,
           {.doc = "post-mortem human subjects or volunteers", .one_of = {"PMHS", "volunteer"}});
  a->Visit("count", &count, {.doc = "number of subjects", .ge = 1});
  a->Visit("anthropometry", &anthropometry, {.doc = "who the subjects were"});
}

template <class A>
void Impactor::Serialize(A* a) {
  a->Visit("mass", &mass, {.doc = "impactor mass", .unit = Dimension::Mass(), .gt = 0.0});
  a->Visit("diameter",
           &diameter,
           {.doc = "impactor face diameter", .unit = Dimension::Length(), .gt = 0.0});
  a->Visit("face", &face, {.doc = "impactor face, e.g. 'rigid disk'", .non_empty = true});
}

template <class A>
void HubImpactSetup::Serialize(A* a) {
  a->Visit("impactor", &impactor, {.doc = "the impactor"});
  a->Visit("speed", &speed, {.doc = "impact speed", .unit = Dimension::Velocity(), .gt = 0.0});
  a->Visit("location", &location, {.doc = "where the impactor strikes", .non_empty = true});
  a->Visit("duration",
           &duration,
           {.doc = "simulated time from first contact", .unit = Dimension::Time(), .gt = 0.0});
}

template <class A>
void TableTopSetup::Serialize(A* a) {
  a->Visit("loading",
           &loading,
           {.doc = "loading device: rigid hub, single diagonal belt or double diagonal belt",
            .one_of = {"hub", "belt", "double_belt"}});
  a->Visit(
      "rate",
      &rate,
      {.doc = "constant rate of the loading device", .unit = Dimension::Velocity(), .gt = 0.0});
  a->Visit("max_deflection",
           &max_deflection,
           {.doc = "chest deflection at which the loading ends",
            .unit = Dimension::Length(),
            .gt = 0.0});
  a->Visit("location", &location, {.doc = "where the load is applied", .non_empty = true});
}

template <class A>
void ThreePointBendingSetup::Serialize(A* a) {
  a->Visit("span",
           &span,
           {.doc = "distance between the supports", .unit = Dimension::Length(), .gt = 0.0});
  a->Visit("rate",
           &rate,
           {.doc = "deflection rate of the load point", .unit = Dimension::Velocity(), .gt = 0.0});
  a->Visit("max_deflection",
           &max_deflection,
           {.doc = "deflection at which the loading ends (unless the bone fractures)",
            .unit = Dimension::Length(),
            .gt = 0.0});
  a->Visit("dynamic", &dynamic, {.doc = "with inertia; false: quasi-static", .optional = true});
  a->Visit("direction",
           &direction,
           {.doc = "loading direction, e.g. antero-posterior", .non_empty = true});
}

template <class A>
void FourPointBendingSetup::Serialize(A* a) {
  a->Visit("span",
           &span,
           {.doc = "distance between the supports", .unit = Dimension::Length(), .gt = 0.0});
  a->Visit("load_at",
           &load_at,
           {.doc = "position of the nearer load as a fraction of the span, e.g. 40 %",
            .unit = Dimension::None(),
            .quantity = true,
            .gt = 0.0,
            .lt = 0.5});
  a->Visit("rate",
           &rate,
           {.doc = "deflection rate of the load points", .unit = Dimension::Velocity(), .gt = 0.0});
  a->Visit("max_deflection",
           &max_deflection,
           {.doc = "deflection at which the loading ends (unless the bone fractures)",
            .unit = Dimension::Length(),
            .gt = 0.0});
  a->Visit("dynamic", &dynamic, {.doc = "with inertia; false: quasi-static", .optional = true});
  a->Visit("direction",
           &direction,
           {.doc = "loading direction, e.g. lateral-medial", .non_empty = true});
}

template <class A>
void PaddedImpactor::Serialize(A* a) {
  a->Visit("mass", &mass, {.doc = "impactor mass", .unit = Dimension::Mass(), .gt = 0.0});
  a->Visit("face", &face, {.doc = "impactor face, e.g. 'styrofoam-padded'", .non_empty = true});
}

template <class A>
void KneeImpactSetup::Serialize(A* a) {
  a->Visit("impactor", &impactor, {.doc = "the impactor"});
  a->Visit("speed", &speed, {.doc = "impact speed", .unit = Dimension::Velocity(), .gt = 0.0});
  a->Visit("impact_distance",
           &impact_distance,
           {.doc = "distance of the impact below the knee-joint centre",
            .unit = Dimension::Length(),
            .ge = 0.0});
  a->Visit("preload",
           &preload,
           {.doc = "axial preload of the leg (foot towards knee)",
            .unit = Dimension::Force(),
            .ge = 0.0});
  a->Visit("location", &location, {.doc = "where the impactor strikes", .non_empty = true});
  a->Visit("duration",
           &duration,
           {.doc = "simulated time from first contact", .unit = Dimension::Time(), .gt = 0.0});
}

template <class A>
void IndentationSetup::Serialize(A* a) {
  a->Visit("activation",
           &activation,
           {.doc = "constant muscle activation, e.g. 0.16 %",
            .unit = Dimension::None(),
            .quantity = true,
            .gt = 0.0,
            .le = 1.0});
  a->Visit(
      "depth", &depth, {.doc = "final indentation depth", .unit = Dimension::Length(), .gt = 0.0});
  a->Visit("rate", &rate, {.doc = "indentation rate", .unit = Dimension::Velocity(), .gt = 0.0});
  a->Visit("indenter_diameter",
           &indenter_diameter,
           {.doc = "diameter of the indenter head", .unit = Dimension::Length(), .gt = 0.0});
  a->Visit("location", &location, {.doc = "where the indenter is pushed in", .non_empty = true});
}

template <class A>
void Setup::Serialize(A* a) {
  a->Visit("hub_impact", &hub_impact, {.doc = "rigid impactor striking a body region"});
  a->Visit("table_top",
           &table_top,
           {.doc = "thorax on a table loaded by a hub or belts at constant rate"});
  a->Visit("three_point_bending",
           &three_point_bending,
           {.doc = "long bone between two supports loaded at mid-span"});
  a->Visit("four_point_bending",
           &four_point_bending,
           {.doc = "long bone between two supports loaded at two symmetric points"});
  a->Visit("knee_impact", &knee_impact, {.doc = "lateral impact of the leg below a fixed femur"});
  a->Visit(
      "indentation", &indentation, {.doc = "indenter pushed into a muscle at constant activation"});
}

std::vector<std::string> Setup::Kinds() const {
  std::vector<std::string> kinds;
  if (hub_impact) kinds.push_back("hub_impact");
  if (table_top) kinds.push_back("table_top");
  if (three_point_bending) kinds.push_back("three_point_bending");
  if (four_point_bending) kinds.push_back("four_point_bending");
  if (knee_impact) kinds.push_back("knee_impact");
  if (indentation) kinds.push_back("indentation");
  return kinds;
}

std::string Setup::Describe() const {
  if (hub_impact) {
    const auto& h = *hub_impact;
    return fmt::format(
        "Hub impact: {:.4g} kg {} of {:.0f} mm diameter at {:.3g} m/s, {}; {:.0f} ms simulated.",
        h.impactor.mass,
        h.impactor.face,
        h.impactor.diameter * 1e3,
        h.speed,
        h.location,
        h.duration * 1e3);
  }
  if (table_top) {
    const auto& t = *table_top;
    const char* device = t.loading == "hub"    ? "rigid hub"
                         : t.loading == "belt" ? "diagonal belt"
                                               : "double diagonal belt";
    return fmt::format(
        "Table-top loading by a {} at {:.3g} m/s, {}, to {:.1f} mm chest deflection (loading "
        "only).",
        device,
        t.rate,
        t.location,
        t.max_deflection * 1e3);
  }
  if (three_point_bending) {
    const auto& b = *three_point_bending;
    return fmt::format(
        "Three-point bending ({}), span {:.0f} mm, {} at {:.3g} m/s to {:.1f} mm or fracture.",
        b.direction,
        b.span * 1e3,
        b.dynamic ? "dynamic" : "quasi-static",
        b.rate,
        b.max_deflection * 1e3);
  }
  if (four_point_bending) {
    const auto& b = *four_point_bending;
    return fmt::format(
        "Four-point bending ({}), span {:.0f} mm, loads at {:.0f} % and {:.0f} % of the span, {} "
        "at "
        "{:.3g} m/s to {:.1f} mm or fracture.",
        b.direction,
        b.span * 1e3,
        b.load_at * 100,
        (1 - b.load_at) * 100,
        b.dynamic ? "dynamic" : "quasi-static",
        b.rate,
        b.max_deflection * 1e3);
  }
  if (knee_impact) {
    const auto& k = *knee_impact;
    return fmt::format(
        "Knee impact: {:.4g} kg {} impactor at {:.3g} m/s ({:.0f} km/h), {} ({:.0f} mm below the "
        "knee "
        "centre), {:.0f} N axial preload; {:.0f} ms simulated.",
        k.impactor.mass,
        k.impactor.face,
        k.speed,
        k.speed * 3.6,
        k.location,
        k.impact_distance * 1e3,
        k.preload,
        k.duration * 1e3);
  }
  if (indentation) {
    const auto& i = *indentation;
    return fmt::format(
        "Indentation by a {:.0f} mm indenter, {}, at {:.3g} % activation, {:.3g} mm/s to {:.1f} "
        "mm.",
        i.indenter_diameter * 1e3,
        i.location,
        i.activation * 100,
        i.rate * 1e3,
        i.depth * 1e3);
  }
  return "";
}

template <class A>
void ModelUse::Serialize(A* a) {
  a->Visit("body_model",
           &body_model,
           {.doc = "body model (solver/models/<name>.yaml)", .optional = true});
  a->Visit("part", &part, {.doc = "the part of the body model the test uses", .non_empty = true});
  a->Visit("state",
           &state,
           {.doc = "passive (PMHS) or active (volunteers: muscles and controllers on)",
            .one_of = {"passive", "active"}});
}

template <class A>
void Channel::Serialize(A* a) {
  a->Visit("name", &name, {.doc = "output channel of the model part", .pattern = "[a-z0-9_]+"});
  a->Visit(
      "quantity", &quantity, {.doc = "physical quantity, e.g. force, length", .non_empty = true});
  a->Visit("unit", &unit, {.doc = "unit for display, e.g. kN", .non_empty = true});
  a->Visit("description", &description, {.doc = "what the channel measures", .non_empty = true});
}

template <class A>
void Interval::Serialize(A* a) {
  a->Visit("start", &start, {.doc = "start of the evaluation interval", .unit = Dimension::Time()});
  a->Visit("end", &end, {.doc = "end of the evaluation interval", .unit = Dimension::Time()});
}

template <class A>
void Processing::Serialize(A* a) {
  a->Visit(
      "cfc", &cfc, {.doc = "SAE J211 channel frequency class of the filter (60, 180, 600, 1000)"});
  a->Visit("padding",
           &padding,
           {.doc = "how the filter extends the signal at its ends",
            .one_of = {"odd_reflect", "even_reflect", "constant", "zero"}});
  a->Visit("pad_duration",
           &pad_duration,
           {.doc = "padding length at each end (default 10 periods of 2.0775 CFC)",
            .unit = Dimension::Time(),
            .ge = 0.0});
  a->Visit(
      "sample_interval",
      &sample_interval,
      {.doc = "sample spacing of the common rating grid", .unit = Dimension::Time(), .gt = 0.0});
  a->Visit("interval", &interval, {.doc = "evaluation interval; absent: the whole response"});
}

template <class A>
void MissingData::Serialize(A* a) {
  a->Visit("paper", &paper, {.doc = "publication holding the data", .non_empty = true});
  a->Visit("figure", &figure, {.doc = "figure or table with the data", .non_empty = true});
  a->Visit("expected_file",
           &expected_file,
           {.doc = "where to put the file (with its .provenance.yaml)", .non_empty = true});
  a->Visit("format", &format, {.doc = "what the file must hold", .non_empty = true});
}

template <class A>
void PeakSpec::Serialize(A* a) {
  a->Visit("mean", &mean, {.doc = "mean peak value with unit"});
  a->Visit("sd", &sd, {.doc = "standard deviation with unit"});
  a->Visit("time_mean", &time_mean, {.doc = "mean time of the peak with unit"});
  a->Visit("time_sd", &time_sd, {.doc = "standard deviation of the time of the peak"});
  a->Visit("source", &source, {.doc = "where the numbers are published", .non_empty = true});
}

template <class A>
void CorridorSpec::Serialize(A* a) {
  a->Visit("id", &id, {.doc = "identifier within the test", .pattern = "[a-z0-9_]+"});
  a->Visit(
      "kind",
      &kind,
      {.doc = "shape of the corridor", .one_of = {"time_band", "xy_band", "specimens", "peak"}});
  a->Visit("x", &x, {.doc = "channel on the x axis, or 'time'", .non_empty = true});
  a->Visit("y", &y, {.doc = "channel on the y axis", .non_empty = true});
  a->Visit("file", &file, {.doc = "data file under corridors/data/ (with its .provenance.yaml)"});
  a->Visit("lower", &lower, {.doc = "curve in the file: lower boundary"});
  a->Visit("upper", &upper, {.doc = "curve in the file: upper boundary"});
  a->Visit("mean", &mean, {.doc = "curve in the file: mean or characteristic average"});
  a->Visit("specimens", &specimens, {.doc = "curves in the file: individual subjects"});
  a->Visit(
      "construct",
      &construct,
      {.doc = "specimens: build a band from them (ARCGen or mean -+ k SD, docs/corridors.md)"});
  a->Visit("peak", &peak, {.doc = "peak target (mean and SD)"});
  a->Visit("missing_data",
           &missing_data,
           {.doc = "for corridors that are not public: what the user must supply"});
  a->Visit("description", &description, {.doc = "what the corridor is", .non_empty = true});
}

template <class A>
void RatingSpec::Serialize(A* a) {
  a->Visit(
      "method",
      &method,
      {.doc = "rating method", .one_of = {"containment", "peak", "iso18571", "cora", "biorank"}});
  a->Visit("corridor", &corridor, {.doc = "id of the corridor rated against", .non_empty = true});
  a->Visit("weight", &weight, {.doc = "weight in the test's score", .optional = true, .gt = 0.0});
  a->Visit("options", &options, {.doc = "method options (see docs/ratings.md)", .optional = true});
}

template <class A>
void InjurySpec::Serialize(A* a) {
  a->Visit("criterion", &criterion, {.doc = "injury criterion", .one_of = InjuryCriteria()});
  a->Visit("channels",
           &channels,
           {.doc = "channels the criterion takes, in its order", .non_empty = true});
  a->Visit("options",
           &options,
           {.doc = "criterion options (docs/injury-criteria.md)", .optional = true});
}

template <class A>
void Gate::Serialize(A* a) {
  a->Visit("threshold", &threshold, {.doc = "minimum score to pass", .ge = 0.0, .le = 1.0});
  a->Visit("enabled", &enabled, {.doc = "false: reported but never gating", .optional = true});
}

template <class A>
void TestCase::Serialize(A* a) {
  a->Visit("id", &id, {.doc = "unique identifier", .pattern = "[a-z0-9_.-]+"});
  a->Visit("title", &title, {.doc = "one-line title", .non_empty = true});
  a->Visit("body_region", &body_region, {.doc = "body region tested", .one_of = BodyRegions()});
  a->Visit("subjects", &subjects, {.doc = "who was tested"});
  a->Visit("citation", &citation, {.doc = "the publication of the experiment"});
  a->Visit("setup", &setup, {.doc = "setup and loading; exactly one kind"});
  a->Visit("model", &model, {.doc = "the body-model part used and its state"});
  a->Visit(
      "channels", &channels, {.doc = "output channels compared with the data", .non_empty = true});
  a->Visit(
      "processing", &processing, {.doc = "processing applied before rating", .optional = true});
  a->Visit("corridors", &corridors, {.doc = "the experimental targets", .non_empty = true});
  a->Visit("ratings", &ratings, {.doc = "how the response is scored", .non_empty = true});
  a->Visit("injury_criteria",
           &injury_criteria,
           {.doc = "injury criteria computed from the response", .optional = true});
  a->Visit("gate", &gate, {.doc = "CI gate threshold"});
  a->Visit("notes", &notes, {.doc = "caveats a reader must know", .optional = true});
}

template void TestCase::Serialize(YamlReadArchive*);
template void TestCase::Serialize(JsonSchemaArchive*);

}  // namespace biofid::validation
