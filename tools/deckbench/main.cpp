// deckbench: evaluate, run and exercise the deck detector on recorded or synthesized frames.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>

#include "commands.hpp"

namespace {

// `deckbench help [CMD]`: the help of deckbench or of one command.
void AddHelpCommand(CLI::App& app, int* exit_code) {
  auto topic = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("help", "Show the help of deckbench, or of a command: deckbench help CMD");
  cmd->add_option("command", *topic, "the command (eval, run, synth, sim)");
  cmd->callback([&app, topic, exit_code]() {
    // (App::help() would show the help command's own help: it is the one parsed.)
    if (topic->empty()) {
      std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
      return;
    }
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      if (sub->get_name() == *topic) {
        std::cout << sub->help();
        return;
      }
    }
    std::fprintf(stderr, "deckbench help: no command '%s' (commands: eval, run, synth, sim)\n",
                 topic->c_str());
    *exit_code = deckbench::kExitUsage;
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"deckbench " DECK_VERSION
               ": find the landing deck in recorded frames and measure how well it is found.\n"
               "Commands: eval, run, synth, sim; `deckbench help CMD` for one of them.\n"
               "Exit codes: 0 ok, 1 bad usage or parameter, 2 no usable input, 3 output could "
               "not be written, 4 a requested threshold was not met."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(DECK_VERSION));
  int exit_code = deckbench::kExitOk;
  deckbench::AddEvalCommand(app, &exit_code);
  deckbench::AddRunCommand(app, &exit_code);
  deckbench::AddSynthCommand(app, &exit_code);
  deckbench::AddSimCommand(app, &exit_code);
  AddHelpCommand(app, &exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e) == 0 ? deckbench::kExitOk : deckbench::kExitUsage;
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e) == 0 ? deckbench::kExitOk : deckbench::kExitUsage;
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e) == 0 ? deckbench::kExitOk : deckbench::kExitUsage;
  } catch (const CLI::ParseError& e) {
    // Every error starts with the command it belongs to.
    const std::vector<CLI::App*> parsed = app.get_subcommands();
    if (parsed.empty()) {
      if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr && argc <= 1)
        std::fprintf(stderr,
                     "deckbench: a command is needed: eval, run, synth or sim "
                     "(deckbench help)\n");
      else
        std::fprintf(stderr, "deckbench: %s\nRun 'deckbench help' for the commands.\n", e.what());
    } else {
      const std::string name = parsed.back()->get_name();
      std::fprintf(stderr, "deckbench %s: %s\nRun 'deckbench help %s' for its options.\n",
                   name.c_str(), e.what(), name.c_str());
    }
    return e.get_exit_code() == 0 ? deckbench::kExitOk : deckbench::kExitUsage;
  }
  return exit_code;
}
