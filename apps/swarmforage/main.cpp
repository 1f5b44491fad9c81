// swarmforage: parse the command line and call one function per subcommand.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include <fmt/format.h>

#include "experiment/config.h"
#include "experiment/run_command.h"

namespace {

void add_config_source(CLI::App& command, sf::ConfigSource& source) {
  command.add_option("file", source.file, "experiment file (TOML); default: built-in paper setup")
      ->check(CLI::ExistingFile);
  command.add_option("--set", source.overrides, "override a key, e.g. --set arena.size_m=10")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

void add_run_command(CLI::App& app, sf::RunOptions& run, int& status) {
  CLI::App* command = app.add_subcommand("run", "simulate one run and print its result");
  add_config_source(*command, run.source);
  command->add_option("--seed", run.source.seed, "root seed (overrides run.seed)");
  command->add_flag("--json", run.json, "print one JSON object");
  command->add_option("--events", run.events_csv, "write every pickup and delivery to a CSV file");
  command->add_flag("--print-config", run.print_config, "print the resolved configuration and exit");
  command->add_flag("-q,--quiet", run.quiet, "print nothing on success");
  command->add_flag("-v,--verbose", run.verbose, "also print algorithm telemetry");
  command->callback([&] { status = sf::run_command(run); });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarmforage: fast, deterministic central-place foraging swarm simulator"};
  app.set_version_flag("--version", "swarmforage 0.1.0");
  app.require_subcommand(1);
  int status = 0;
  sf::RunOptions run;
  add_run_command(app, run, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "swarmforage: %s (see --help)\n", e.what());
    return 2;
  } catch (const sf::ConfigError& e) {
    std::fprintf(stderr, "swarmforage: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmforage: error: %s\n", e.what());
    return 1;
  }
  return status;
}
