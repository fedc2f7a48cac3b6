// Subcommand registry of the `cac` binary. Each cmd_*.cpp registers itself at static
// initialisation with CAC_REGISTER_COMMAND, so adding a subcommand touches one file only.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace cac::app {

// Builds the subcommand on `app` (name, description, options) and sets its callback.
// The callback throws cac::UsageError (exit 2) or cac::RuntimeFailure (exit 1) on error,
// and may set exit_code() to 1 for an outcome that is a failure without an exception.
using CommandSetup = std::function<void(CLI::App& app)>;

struct CommandEntry {
  std::string name;
  int order;  // position in --help
  CommandSetup setup;
};

std::vector<CommandEntry>& command_registry();
int& exit_code();

struct CommandRegistrar {
  CommandRegistrar(std::string name, int order, CommandSetup setup) {
    command_registry().push_back({std::move(name), order, std::move(setup)});
  }
};

}  // namespace cac::app

#define CAC_REGISTER_COMMAND(name, order, fn) \
  static const ::cac::app::CommandRegistrar cac_registrar_##fn{name, order, fn};
