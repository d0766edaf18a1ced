// What a load-case folder of a public HBM validation repository holds, in the layout of
// saferhbm/validation:
//   <study>/data/experiment_data/<name>.csv                      corridors and specimen curves:
//                                                                 (x, y) column pairs, ';'
//   <study>/data/processed/<model>/<load case>/Dynasaur_output.csv  a model's outputs
// read into what `biofid import` can say from it in machine-readable form: the experiment
// files' curves (a pair named with "up"/"upper"/"max" and one with "low"/"lower"/"min" and the
// same rest is a band; the others are specimens), every model's outputs per load case (the
// Dynasaur reader: objects, channels, units), and which experiment file belongs to which load
// case (the same name, or the only one). Nothing else is guessed.
//
//   const ImportSource src = ReadImportSource("validation/Guillemot-1998-Pelvis");  // InputError
//   for (const LoadCase& c : src.load_cases) ... c.experiment, c.outputs ...
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "validation/readers/channel_table.h"

namespace biofid::validation {

struct ExperimentFile {
  std::filesystem::path path;
  std::string name;  // the file's stem
  char delimiter = ';';
  struct Pair {
    std::string x, y;  // column headers
  };
  std::vector<Pair> pairs;
  struct Band {
    std::string id;            // the name's rest, e.g. "corr"
    std::string lower, upper;  // the x column headers of the two pairs (curve names)
  };
  std::vector<Band> bands;
  std::vector<std::string> specimens;  // x column headers of the other pairs
};

struct ModelOutput {
  std::string model;               // the folder under data/processed, e.g. "SAFER_11.0"
  std::filesystem::path file;      // its Dynasaur_output.csv
  readers::ChannelTable channels;  // as the Dynasaur reader reads it
};

struct LoadCase {
  std::string name;                  // its folder below the model's, e.g. "Acetabulum_dynamic"
  std::optional<size_t> experiment;  // index into ImportSource::experiments; none: not known
  std::vector<ModelOutput> outputs;  // one per model that has it
};

struct ImportSource {
  std::filesystem::path dir;
  std::string study;  // the folder's name, e.g. "Guillemot-1998-Pelvis"
  std::vector<ExperimentFile> experiments;
  std::vector<std::string> models;
  std::vector<LoadCase> load_cases;
};

ImportSource ReadImportSource(const std::filesystem::path& dir);

}  // namespace biofid::validation
