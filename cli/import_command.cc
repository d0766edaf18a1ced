// biofid import: a load-case folder of a public HBM validation repository (the layout of
// saferhbm/validation) as a draft catalog entry with its data and provenance, plus a response
// set per model; what the folder does not say is a draft field that lint lists.
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "validation/importer/import_draft.h"
#include "validation/importer/import_source.h"

namespace biofid::cli {
namespace {

struct ImportArgs {
  std::string dir;
  std::string out;
};

}  // namespace

void AddImportCommand(CLI::App& app, int* exit_code) {
  auto* sub = app.add_subcommand(
      "import",
      "Draft catalog entries from a load-case folder in the layout of saferhbm/validation\n"
      "(data/experiment_data/*.csv, data/processed/<model>/<load case>/Dynasaur_output.csv):\n"
      "OUT/catalog/<id>.yaml, OUT/corridors/data/<study>/ (the experiment files with their\n"
      "provenance) and OUT/responses/<model>/ (a response set of the outputs). What the folder\n"
      "does not say is a \"DRAFT:\" value: `biofid lint --catalog OUT/catalog --data-root OUT`\n"
      "lists them until they are filled in (docs/cli.md).\n"
      "Exit: 0 written, 2 bad input (nothing written).");
  auto a = std::make_shared<ImportArgs>();
  sub->add_option("dir", a->dir, "the load-case folder, e.g. validation/Guillemot-1998-Pelvis")
      ->required();
  sub->add_option("--out", a->out, "output folder (replaced whole)")->required();
  sub->callback([a, exit_code] {
    *exit_code = RunGuarded([&] {
      const validation::ImportSource src = validation::ReadImportSource(a->dir);
      const validation::ImportSummary s = validation::WriteImportDraft(src, a->out);
      fmt::print("imported {}: {} draft test(s), {} data file(s), {} response set(s) into {}\n",
                 src.study,
                 s.tests.size(),
                 s.data_files.size(),
                 s.response_sets.size(),
                 a->out);
      for (const auto& id : s.tests) fmt::print("  catalog/{}.yaml\n", id);
      for (const auto& r : s.response_sets) fmt::print("  {}/responses.yaml\n", r);
      fmt::print("{} draft field(s) to fill in: biofid lint --catalog {}/catalog --data-root {}\n",
                 s.draft_fields,
                 a->out,
                 a->out);
      return kExitOk;
    });
  });
}

}  // namespace biofid::cli
