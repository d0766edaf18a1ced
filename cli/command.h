// The biofid command line: one file per subcommand, each adding itself to the CLI11 app.
//
// A subcommand only parses arguments and calls the libraries. Exit codes (documented in
// docs/cli.md and `biofid --help`):
//   0  success (gate: every gated test passed)
//   1  the verdict is negative (gate failed, a test errored where that counts as failure)
//   2  bad input: malformed or invalid files or arguments; nothing was written
//   3  internal error (a bug): please report it
#pragma once

#include <functional>

namespace CLI {
class App;
}  // namespace CLI

namespace biofid::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;

// Each subcommand registers a callback that returns its exit code.
using CommandResult = std::function<int()>;

void AddListCommand(CLI::App& app, int* exit_code);
void AddLintCommand(CLI::App& app, int* exit_code);
void AddRunCommand(CLI::App& app, int* exit_code);
void AddRateCommand(CLI::App& app, int* exit_code);
void AddImportCommand(CLI::App& app, int* exit_code);
void AddReportCommand(CLI::App& app, int* exit_code);
void AddGateCommand(CLI::App& app, int* exit_code);
void AddHistoryCommand(CLI::App& app, int* exit_code);
void AddSchemaCommand(CLI::App& app, int* exit_code);
void AddSimulateCommand(CLI::App& app, int* exit_code);
void AddScoreCommand(CLI::App& app, int* exit_code);
void AddCorridorCommand(CLI::App& app, int* exit_code);
void AddCalibrateCommand(CLI::App& app, int* exit_code);

// Runs `body`, mapping InputError to exit code 2 with the diagnostics on stderr and any other
// exception to exit code 3.
int RunGuarded(const std::function<int()>& body);

}  // namespace biofid::cli
