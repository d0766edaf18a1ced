// Published data files and their provenance.
//
// Every file under corridors/data/ has a sidecar `<file>.provenance.yaml` that says where the
// numbers come from (the original experiment, who digitised them from which repository and
// commit or page, the licence) and how to read the file (separator, header rows, layout,
// units). Files are copied verbatim from their source: the sidecar, not an edit, adapts them.
// The sidecar format is documented in docs/corridor-data.md.
//
// Three layouts cover the published data:
//   pairs:    (x, y) column pairs, one curve per pair, named in header row `name_row` of the
//             pair's x column (optionally through `name_regex`, group 1), e.g. Lebarbé 2012,
//             Kroell 1971, Kent 2004, Viano 1989.
//   columns:  one shared x column (`x_column`, default the first) and one curve per other
//             column, named in header row `name_row`, e.g. NBDL time histories.
//   explicit: no implicit curves; only those listed under `curves:`.
// `curves:` (any layout) declares further curves: from two named columns (in either order, so
// (y, x) pairs are fine), with their own units, from one block of rows when empty rows split a
// column into several polylines, and as the upper or lower branch of a closed polygon
// (`part:`), e.g. Viano 1989's Thorax.csv and the `corr` polygon of PL_5.2.csv. A curve can
// also be derived from a layout curve (`of:`).
//
//   const DataFile file = LoadDataFile("corridors/data/lebarbe2012/hub.csv");  // InputError
//   Curve upper = file.ReadCurve("low_speed_4_3_max", Dimension::Length(), Dimension::Force());
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostics.h"
#include "core/signal.h"
#include "core/units.h"
#include "corridors/construction/build_corridor.h"

namespace biofid::corridors {

// A paper's supplementary material the numbers were taken from.
struct Supplement {
  std::string of;    // the publication it supplements (citation)
  std::string url;   // where the supplement is published ...
  std::string doi;   // ... or its DOI
  std::string file;  // the supplement's file (or table) the numbers come from
  template <class A>
  void Serialize(A* a);
};

// Numbers digitised from a figure by whoever made the file (`by`).
struct Digitisation {
  std::string tool;    // e.g. "WebPlotDigitizer 4.6"
  std::string figure;  // e.g. "Yamada 1970, Fig. 85"
  template <class A>
  void Serialize(A* a);
};

// Where the numbers were taken from: exactly one of a public repository (repository, commit
// and path), a paper's supplement, a digitisation (tool and figure), or a page (a web page or
// printed table they were transcribed from); a corridor biofid built says so in
// `construction`. CheckSource() holds the rule, for the loader (lint) and the tests alike.
struct Digitization {
  std::string by;          // who digitised or processed the numbers
  std::string repository;  // e.g. "saferhbm/validation"
  std::string commit;      // full commit hash of the repository
  std::string path;        // path of the file in the repository
  std::string page;        // or a web page / printed table
  std::optional<Supplement> supplement;
  std::optional<Digitisation> digitised;
  template <class A>
  void Serialize(A* a);
};

// One curve declared in the sidecar (see docs/corridor-data.md).
struct CurveSpec {
  std::string name;
  std::string of;    // derive from this curve of the layout (or of a joined file) ...
  std::string x, y;  // ... or read these columns (header text in name_row) ...
  int x_index = 0;   // ... or these (1-based file columns), for files whose headers repeat ...
  int y_index = 0;
  std::string mean;  // ... or mean + k_sd * sd of two curves (e.g. in two joined files)
  std::string sd;
  std::optional<double> k_sd;
  std::optional<bool> sort_by_x;  // sort the points by x, stably (a time that runs backwards)
  std::string x_unit;             // units of this curve's stored values; default the format's
  std::string y_unit;
  int block = 0;     // 1-based run of non-empty rows of the x and y columns; 0: there is one
  std::string part;  // "upper" or "lower" branch of a closed polygon; empty: the whole curve
  // "sorted": a digitised time history whose points step back in time at places (digitisation
  // jitter) is read ordered by time, points of equal time merged to their mean value; the file
  // stays as published. Default "as_stored": time must increase.
  std::string time_order = "as_stored";
  template <class A>
  void Serialize(A* a);
};

struct DataFormat {
  std::string delimiter = "auto";  // ";", "," or "auto"
  int header_rows = 1;
  std::string layout = "pairs";                     // "pairs", "columns" or "explicit"
  int name_row = 1;                                 // 1-based header row holding curve names
  std::string name_regex;                           // optional: group 1 of it is the name
  std::string x_column;                             // "columns" layout: name of the shared x column
  std::string x_unit;                               // unit of x values as stored, e.g. "mm", "ms"
  std::string y_unit;                               // unit of y values as stored, e.g. "N", "kN"
  std::map<std::string, std::string> column_units;  // header -> unit, where a column differs
  std::optional<bool> sort_by_x;  // every curve sorted by x (the file's time runs backwards)
  std::vector<std::string> join;  // data files (same folder) whose curves join this file's
  std::vector<CurveSpec> curves;  // further (or, with layout explicit, all) curves
  template <class A>
  void Serialize(A* a);
};

// How a corridor file written by `biofid corridor build` was made.
struct ConstructionProvenance {
  ConstructionOptions options;
  std::vector<std::string> inputs;  // every specimen as "file:curve"
  std::string description;          // ConstructionRecord::Describe()
  template <class A>
  void Serialize(A* a);
};

struct Provenance {
  std::string original;  // citation of the original experiment
  std::optional<std::string> doi;
  std::optional<std::string> url;
  Digitization source;
  std::string licence;
  std::string copied_from;  // optional: the local file this is a verbatim copy of
  std::string notes;
  DataFormat format;
  std::optional<ConstructionProvenance> construction;  // only for constructed corridors
  template <class A>
  void Serialize(A* a);
};

// The sidecar's source rule (Digitization): problems as (key, rule) pairs; none when valid.
std::vector<std::pair<std::string, std::string>> CheckSource(const Provenance& p);

class DataFile {
 public:
  std::string path;
  Provenance provenance;
  // what the sidecar declares is done to the stored numbers on load (sorting, units per column,
  // joined files, mean +- k SD curves), one sentence each, for the report; the numbers in the
  // file are never edited
  std::vector<std::string> transformations;

  // Names of the curves in the file, in file order, then the declared ones.
  std::vector<std::string> CurveNames() const;
  // The named curve in SI. InputError when the name is unknown (with the closest name), when the
  // stored units are not of the expected dimensions, or when the x and y columns differ in
  // length; for time histories also when time does not increase.
  Curve ReadCurve(const std::string& name, Dimension x, Dimension y) const;

  // The units a curve's values are stored in (declared per curve or for the whole file).
  struct Units {
    std::string x, y;
  };
  Units UnitsOf(const std::string& name) const;
  // The stored points in SI, in file order, with the dimensions of the declared units ("lb"
  // alone reads as a force). No time-history check: a closed force-time polygon reads too.
  Curve ReadCurveAsStored(const std::string& name) const;

 private:
  friend class DataFileLoader;  // data_file_loader.cc
  struct Column {
    std::string name;
    std::vector<double> x, y;        // raw numbers as stored
    std::vector<int> lines;          // file line of each x value, for messages
    int x_column = 0, y_column = 0;  // 1-based file columns, for messages
    std::string x_unit, y_unit;
    bool sort_time = false;  // CurveSpec::time_order == "sorted"
    std::string x_unit_key = "format.x_unit", y_unit_key = "format.y_unit";  // sidecar keys
    std::string file;  // where the numbers are (a joined file's path), for messages
  };
  const Column& Find(const std::string& name) const;
  // Sorts a column's points by x, stably (equal x keep their order; a time history then names
  // them as not increasing).
  static void SortByX(Column* c);
  Curve Convert(const Column& column, Dimension x, Dimension y, bool time_history) const;
  // A unit diagnostic at the sidecar's line of `key`.
  Diagnostic UnitProblem(const std::string& key, const std::string& unit, std::string rule) const;
  std::vector<Column> columns_;
  std::map<std::string, std::pair<int, int>> key_lines_;  // sidecar key -> (line, column)
};

// Loads a data file with its sidecar; every problem (missing sidecar, malformed sidecar, a
// source that says nowhere the numbers come from, bad numbers with file:line:column, empty
// file, unknown or ambiguous columns, a unit that does not read, a polygon that cannot be
// split, a joined file that fails) is reported as one InputError, each problem once and at its
// line of the sidecar or the data file.
DataFile LoadDataFile(const std::filesystem::path& file);
// The same for a file joined `depth` levels deep (a joined file cannot join further files).
DataFile LoadDataFileAt(const std::filesystem::path& file, int depth);

// The sidecar path of a data file.
std::filesystem::path ProvenancePath(const std::filesystem::path& data_file);
// The diagnostic for a data file without its sidecar, or nothing (lint and the loader use it).
std::optional<Diagnostic> MissingProvenance(const std::filesystem::path& data_file);

}  // namespace biofid::corridors
