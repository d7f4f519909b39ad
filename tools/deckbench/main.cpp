// deckbench: evaluate, run and exercise the deck detector on recorded or synthesized frames.
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"deckbench " DECK_VERSION
               ": find the landing deck in recorded frames and measure how well it is found.\n"
               "Exit codes: 0 ok, 1 bad usage or parameter, 2 no usable input, 3 output could "
               "not be written, 4 a requested threshold was not met."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(DECK_VERSION));
  int exit_code = deckbench::kExitOk;
  deckbench::AddEvalCommand(app, &exit_code);
  deckbench::AddRunCommand(app, &exit_code);
  deckbench::AddSynthCommand(app, &exit_code);
  deckbench::AddSimCommand(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? deckbench::kExitOk : deckbench::kExitUsage;
  }
  return exit_code;
}
