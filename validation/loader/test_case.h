// TestCase: one published experiment in the catalog, as written in
// validation/catalog/<region>/<id>.yaml. The published JSON Schema
// (validation/catalog/schema.json, `biofid schema`) is generated from these declarations, and
// the strict loader reads them, so the two always agree. docs/catalog-format.md explains every
// key with the frontal hub test as the example.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "corridors/construction/build_corridor.h"

namespace biofid::validation {

struct Citation {
  std::vector<std::string> authors;  // "Surname I."
  int year = 0;
  std::string title;
  std::string venue;  // journal or proceedings, volume and pages
  std::optional<std::string> doi;
  std::optional<std::string> url;
  template <class A>
  void Serialize(A* a);
};

struct Anthropometry {
  std::string reference;          // what the responses represent, e.g. "AM50 (scaled)", "as tested"
  std::optional<double> mass;     // kg, mean of the subjects
  std::optional<double> stature;  // m
  std::optional<std::string> age;  // e.g. "54-85 y"
  std::optional<std::string> sex;  // e.g. "8 M, 7 F"
  template <class A>
  void Serialize(A* a);
};

struct Subjects {
  std::string type;  // "PMHS" or "volunteer"
  int count = 0;
  Anthropometry anthropometry;
  template <class A>
  void Serialize(A* a);
};

struct Impactor {
  double mass = 0;      // kg
  double diameter = 0;  // m
  std::string face;     // "rigid disk", ...
  template <class A>
  void Serialize(A* a);
};

// A pendulum or free-flight impactor striking a body region.
struct HubImpactSetup {
  Impactor impactor;
  double speed = 0;      // m/s
  std::string location;  // e.g. "mid-sternum, 4th intercostal space"
  double duration = 0;   // s, simulated time
  template <class A>
  void Serialize(A* a);
};

// Non-impact loading of the supine thorax on a table (Kent 2004): a hub or belts driven at a
// constant rate until the chest deflection reaches max_deflection (loading only).
struct TableTopSetup {
  std::string loading;        // "hub", "belt" (single diagonal), "double_belt" (two diagonals)
  double rate = 0;            // m/s, constant rate of the loading device
  double max_deflection = 0;  // m, the loading ends at this chest deflection
  std::string location;       // where the load is applied
  template <class A>
  void Serialize(A* a);
};

// Bending of an isolated long bone between two simple supports, displacement-controlled at a
// constant rate, until max_deflection (or fracture). Three-point: one load at mid-span.
struct ThreePointBendingSetup {
  double span = 0;            // m, distance between the supports
  double rate = 0;            // m/s, deflection rate of the load point
  double max_deflection = 0;  // m
  bool dynamic = false;       // with inertia; false: quasi-static
  std::string direction;      // loading direction, e.g. "antero-posterior"
  template <class A>
  void Serialize(A* a);
};

// Symmetric four-point bending: two loads at load_at and 1 - load_at of the span.
struct FourPointBendingSetup {
  double span = 0;            // m
  double load_at = 0;         // fraction of the span from a support to the nearer load
  double rate = 0;            // m/s, deflection rate of the load points
  double max_deflection = 0;  // m
  bool dynamic = false;
  std::string direction;
  template <class A>
  void Serialize(A* a);
};

struct PaddedImpactor {
  double mass = 0;   // kg
  std::string face;  // e.g. "styrofoam-padded"
  template <class A>
  void Serialize(A* a);
};

// Lateral impact of the leg below a fixed femur under an axial preload (Kajzer 1997/1999).
struct KneeImpactSetup {
  PaddedImpactor impactor;
  double speed = 0;            // m/s
  double impact_distance = 0;  // m, below the knee-joint centre
  double preload = 0;          // N, axial, foot towards knee
  std::string location;        // e.g. "proximal tibia (shear test)"
  double duration = 0;         // s
  template <class A>
  void Serialize(A* a);
};

// Indentation of a muscle against the bone at constant activation (Iwamoto 2009).
struct IndentationSetup {
  double activation = 0;         // 0..1, constant
  double depth = 0;              // m, final indentation
  double rate = 0;               // m/s
  double indenter_diameter = 0;  // m
  std::string location;
  template <class A>
  void Serialize(A* a);
};

// Exactly one member is set: the kind of experiment.
struct Setup {
  static constexpr bool kExactlyOneKey = true;  // the schema says so too
  std::optional<HubImpactSetup> hub_impact;
  std::optional<TableTopSetup> table_top;
  std::optional<ThreePointBendingSetup> three_point_bending;
  std::optional<FourPointBendingSetup> four_point_bending;
  std::optional<KneeImpactSetup> knee_impact;
  std::optional<IndentationSetup> indentation;
  template <class A>
  void Serialize(A* a);
  // The kinds that are set (the loader requires exactly one).
  std::vector<std::string> Kinds() const;
  // One sentence for reports: what was done, with the numbers.
  std::string Describe() const;
};

struct ModelUse {
  std::string body_model = "am50";  // body model name (solver/models/<name>.yaml)
  std::string part;                 // a part of the body model, e.g. "thorax_frontal"
  std::string state;                // "passive" (PMHS) or "active" (volunteers)
  template <class A>
  void Serialize(A* a);
};

struct Channel {
  std::string name;      // as the model part outputs it, e.g. "impactor_force"
  std::string quantity;  // dimension name, e.g. "force"
  std::string unit;      // display unit, e.g. "kN"
  std::string description;
  template <class A>
  void Serialize(A* a);
};

struct Interval {
  std::optional<double> start;  // s
  std::optional<double> end;    // s
  template <class A>
  void Serialize(A* a);
};

struct Processing {
  std::optional<int> cfc;                 // SAE J211 channel frequency class: 60, 180, 600, 1000
  std::optional<std::string> padding;     // CFC padding policy (validation/processing/cfc_filter.h)
  std::optional<double> pad_duration;     // s
  std::optional<double> sample_interval;  // s, common grid for rating
  std::optional<Interval> interval;       // evaluation interval (absent: the whole response)
  template <class A>
  void Serialize(A* a);
};

// Data the user must supply for a test whose corridors are not public.
struct MissingData {
  std::string paper;          // the publication holding the data
  std::string figure;         // which figure or table
  std::string expected_file;  // where to put it (with its .provenance.yaml)
  std::string format;         // what the file must hold
  template <class A>
  void Serialize(A* a);
};

struct PeakSpec {
  std::string mean;  // quantity, e.g. "4.5 kN"
  std::string sd;    // quantity
  std::optional<std::string> time_mean;
  std::optional<std::string> time_sd;
  std::string source;  // where the numbers are published
  template <class A>
  void Serialize(A* a);
};

struct CorridorSpec {
  std::string id;
  std::string kind;                  // "time_band", "xy_band", "specimens", "peak"
  std::string x;                     // a channel name, or "time"
  std::string y;                     // a channel name
  std::optional<std::string> file;   // data file under corridors/data/
  std::optional<std::string> lower;  // curve names in the file (bands)
  std::optional<std::string> upper;
  std::optional<std::string> mean;
  std::optional<std::vector<std::string>> specimens;        // curve names (specimen sets)
  std::optional<corridors::ConstructionOptions> construct;  // build a band from the specimens
  std::optional<PeakSpec> peak;
  std::optional<MissingData> missing_data;
  std::string description;
  template <class A>
  void Serialize(A* a);
};

struct RatingSpec {
  std::string method;    // "containment", "peak", "iso18571", "cora", "biorank"
  std::string corridor;  // a corridor id
  double weight = 1.0;
  std::map<std::string, std::string> options;  // method options, checked by the method
  template <class A>
  void Serialize(A* a);
};

// An injury criterion computed from the response (validation/injury/): which criterion, from
// which channels (in the order the criterion takes them), with which options.
struct InjurySpec {
  std::string criterion;              // "hic15", "vc", "knee", ... (InjuryCriteria())
  std::vector<std::string> channels;  // channel names
  std::map<std::string, std::string> options;
  template <class A>
  void Serialize(A* a);
};

struct Gate {
  double threshold = 0;  // the test passes when its score is at least this
  bool enabled = true;   // false: reported, never gating
  template <class A>
  void Serialize(A* a);
};

struct TestCase {
  std::string id;
  std::string title;
  std::string body_region;
  Subjects subjects;
  Citation citation;
  Setup setup;
  ModelUse model;
  std::vector<Channel> channels;
  Processing processing;
  std::vector<CorridorSpec> corridors;
  std::vector<RatingSpec> ratings;
  std::vector<InjurySpec> injury_criteria;
  Gate gate;
  std::string notes;  // caveats a reader must know (e.g. skeletal vs total deflection)
  std::string file;   // where it was loaded from (not a YAML key)
  template <class A>
  void Serialize(A* a);
};

const std::vector<std::string>& BodyRegions();
const std::vector<std::string>& InjuryCriteria();

}  // namespace biofid::validation
