// The deckbench subcommands. Each Add*Command registers a subcommand on the app; when it runs,
// it stores its exit code in *exit_code (see ExitCode).
#pragma once

#include <CLI/CLI.hpp>

namespace deckbench {

/// Exit codes of deckbench, documented in `deckbench --help`.
enum ExitCode : int {
  kExitOk = 0,         ///< success
  kExitUsage = 1,      ///< bad command line or parameter value
  kExitInput = 2,      ///< no usable input (missing folder, unreadable annotations, ...)
  kExitOutput = 3,     ///< an output file or folder could not be written
  kExitThreshold = 4,  ///< a requested quality threshold (e.g. --min-f1) was not met
};

void AddEvalCommand(CLI::App& app, int* exit_code);
void AddRunCommand(CLI::App& app, int* exit_code);
void AddSynthCommand(CLI::App& app, int* exit_code);
void AddSimCommand(CLI::App& app, int* exit_code);

}  // namespace deckbench
