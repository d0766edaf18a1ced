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
#include "solver/body_model.h"
#include "validation/experiments/experiment.h"
#include "validation/experiments/setup.h"
#include "validation/loader/gate_policy.h"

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

// The span of a rating, applied to the model's response and to the experiment alike
// (validation/processing/rating_window.h). Each bound is a keyword or a time ("12 ms"):
//   start: reference (default: where the reference starts), response, or a time;
//   end:   reference (default), response, response_peak (the response's largest magnitude),
//          response_failure (the test's `fractured` channel reaches 1; the reference's end when
//          it never does), or a time.
struct RatingWindowSpec {
  std::optional<std::string> start;
  std::optional<std::string> end;
  template <class A>
  void Serialize(A* a);
};

// The test's time origin: t = 0 where `channel` first reaches `threshold` in magnitude, in the
// model's response and in every experimental time history of the test (each specimen at its
// own onset), e.g. contact onset in a record that starts before the impactor reaches the bone.
struct TimeOrigin {
  std::string channel;    // a channel of the test
  std::string threshold;  // a quantity of the channel's dimension, e.g. "0.5 kN"
  template <class A>
  void Serialize(A* a);
};

struct Processing {
  std::optional<int> cfc;                 // SAE J211 channel frequency class: 60, 180, 600, 1000
  std::optional<std::string> padding;     // CFC padding policy (validation/processing/cfc_filter.h)
  std::optional<double> pad_duration;     // s
  std::optional<double> sample_interval;  // s, common grid for rating
  std::optional<Interval> interval;       // evaluation interval (absent: the whole response)
  std::optional<TimeOrigin> time_origin;  // absent: t = 0 of the simulation and of the records
  std::optional<RatingWindowSpec> window;  // every rating's window (absent: the reference's span)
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
  // bands whose boundaries are published as separate files (Shaw 2009): where lower, upper or
  // mean are read, when not from `file`
  std::optional<std::string> lower_file;
  std::optional<std::string> upper_file;
  std::optional<std::string> mean_file;
  std::optional<std::vector<std::string>> specimens;        // curve names (specimen sets)
  std::optional<corridors::ConstructionOptions> construct;  // build a band from the specimens
  std::optional<PeakSpec> peak;
  std::optional<MissingData> missing_data;
  std::optional<std::string> xy_part;  // x-y: "loading" or "loading_and_unloading" (xy_path.h)
  std::string description;
  template <class A>
  void Serialize(A* a);
};

struct RatingSpec {
  std::string method;    // "containment", "peak", "iso18571", "cora", "biorank"
  std::string corridor;  // a corridor id
  double weight = 1.0;
  std::map<std::string, std::string> options;  // method options, checked by the method
  std::optional<RatingWindowSpec> window;      // absent: processing.window, else the reference's
  template <class A>
  void Serialize(A* a);
};

// An injury criterion computed from the response (validation/injury/): which criterion, from
// which channels (in the order the criterion takes them), with which options.
struct InjurySpec {
  std::string criterion;              // "hic15", "vc", "knee", ... (injury/criteria.h)
  std::vector<std::string> channels;  // channel names
  std::map<std::string, std::string> options;
  template <class A>
  void Serialize(A* a);
};

struct TestCase {
  std::string id;
  std::string title;
  std::string body_region;
  Subjects subjects;
  Citation citation;
  Setup setup;  // validation/experiments/setup.h: exactly one kind
  ModelUse model;
  std::vector<Channel> channels;
  Processing processing;
  std::vector<CorridorSpec> corridors;
  std::vector<RatingSpec> ratings;
  std::vector<InjurySpec> injury_criteria;
  std::optional<GateSpec> gate;  // absent: the catalog's policy (validation/catalog/gate.yaml)
  std::string notes;             // caveats a reader must know (e.g. skeletal vs total deflection)
  std::string file;              // where it was loaded from (not a YAML key)
  template <class A>
  void Serialize(A* a);
};

const std::vector<std::string>& BodyRegions();

// The experiment of a test case on its body model's part (the catalog loader makes it once per
// test; LoadedTestCase::experiment), or null with diagnostics. The setup's data paths are
// relative to `data_root` (the catalog's; biofid's data folder by default).
std::unique_ptr<Experiment> MakeExperiment(const TestCase& test,
                                           const solver::BodyModel& body,
                                           Diagnostics* diag);
std::unique_ptr<Experiment> MakeExperiment(const TestCase& test,
                                           const solver::BodyModel& body,
                                           const std::filesystem::path& data_root,
                                           Diagnostics* diag);

}  // namespace biofid::validation
