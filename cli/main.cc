// biofid: validation-corridor test suite and calibration framework for human body models.
#include <CLI/CLI.hpp>

#include "cli/command.h"

int main(int argc, char** argv) {
  CLI::App app{
      "biofid: run published PMHS and volunteer tests on a human body model, score the responses "
      "against the experimental corridors, report and gate.\n"
      "Exit codes: 0 success, 1 negative verdict (gate failed), 2 bad input, 3 internal error."};
  app.require_subcommand(1);
  int exit_code = biofid::cli::kExitOk;
  biofid::cli::AddListCommand(app, &exit_code);
  biofid::cli::AddLintCommand(app, &exit_code);
  biofid::cli::AddRunCommand(app, &exit_code);
  biofid::cli::AddRateCommand(app, &exit_code);
  biofid::cli::AddReportCommand(app, &exit_code);
  biofid::cli::AddGateCommand(app, &exit_code);
  biofid::cli::AddHistoryCommand(app, &exit_code);
  biofid::cli::AddSchemaCommand(app, &exit_code);
  biofid::cli::AddSimulateCommand(app, &exit_code);
  biofid::cli::AddScoreCommand(app, &exit_code);
  biofid::cli::AddCorridorCommand(app, &exit_code);
  biofid::cli::AddCalibrateCommand(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 returns 0 for --help; argument errors are bad input.
    return code == 0 ? biofid::cli::kExitOk : biofid::cli::kExitBadInput;
  }
  return exit_code;
}
