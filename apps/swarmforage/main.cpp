// swarmforage: parse the command line and call one function per subcommand.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli/evolve_command.h"
#include "cli/export_command.h"
#include "cli/frames_command.h"
#include "cli/import_argos_command.h"
#include "cli/mpi_sweep.h"
#include "cli/report_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "cluster/mpi_env.h"
#include "config/config.h"
#include "config/file_io.h"
#include "fidelity/fidelity_bench.h"
#include "store/build_info.h"

namespace {

/// Integer options: decimal digits in [min, max]. CLI11 alone saturates out-of-range
/// values (--seed 99999999999999999999 ran with seed 2^63-1) and accepts hex.
CLI::Validator integer_in(std::int64_t min, std::int64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        std::int64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (!text.empty() && error == std::errc() && stop == end && value >= min && value <= max)
          return {};
        return fmt::format("expected an integer in [{}, {}], got '{}'", min, max,
                           sf::quote_input(text));
      },
      "");
}

/// Path options: an empty value is an error, not "no file" (--events "" wrote nothing).
CLI::Validator path_given(const char* what = "a file name") {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        return text.empty() ? fmt::format("expected {}, got an empty string", what) : "";
      },
      "");
}

/// Text values quoted in CLI11's own messages are cut like every other quote.
CLI::Validator member_of(std::vector<std::string> names) {
  return CLI::Validator(
      [names](std::string& text) -> std::string {
        for (const auto& name : names)
          if (text == name) return {};
        std::string list;
        for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
        return fmt::format("expected one of {}, got '{}'", list, sf::quote_input(text));
      },
      "");
}

/// CLI::ExistingFile with the name quoted like every other input (cut, one line).
CLI::Validator existing_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        if (path.empty()) return "expected a file name, got an empty string";
        std::error_code error;
        const auto status = std::filesystem::status(path, error);
        if (status.type() == std::filesystem::file_type::not_found)
          return fmt::format("File does not exist: {}", sf::quote_input(path));
        if (std::filesystem::is_directory(status))
          return fmt::format("File is actually a directory: {}", sf::quote_input(path));
        return {};
      },
      "FILE");
}

void add_config_source(CLI::App& command, sf::ConfigSource& source) {
  command.add_option("file", source.file, "experiment file (TOML); default: built-in paper setup")
      ->check(existing_file());
  command.add_option("--set", source.overrides, "override a key, e.g. --set arena.size_m=10")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

void add_run_command(CLI::App& app, sf::RunOptions& run, int& status) {
  CLI::App* command = app.add_subcommand("run", "simulate one run and print its result");
  static std::string events, replay, timeseries;
  add_config_source(*command, run.source);
  command->add_option("--seed", run.source.seed, "root seed (overrides run.seed)")
      ->check(integer_in(0, INT64_MAX));
  command->add_flag("--json", run.json, "print one JSON object");
  CLI::Option* events_option =
      command
          ->add_option("--events", events,
                       "write every pickup and delivery to a CSV file (- = standard output)")
          ->check(path_given());
  command->add_flag("--print-config", run.print_config,
                    "print the resolved configuration and exit");
  command->add_flag("-q,--quiet", run.quiet, "print nothing on success");
  command->add_flag("-v,--verbose", run.verbose, "also print algorithm telemetry");
  CLI::Option* replay_option =
      command
          ->add_option("--replay", replay,
                       "write a self-contained HTML replay of the run to this file (- = standard "
                       "output)")
          ->check(path_given());
  command
      ->add_option("--replay-every-ticks", run.replay_every_ticks,
                   "replay sampling interval in ticks (default 8 = 0.5 s at 16 tps)")
      ->check(integer_in(1, 1'000'000));
  CLI::Option* timeseries_option =
      command
          ->add_option("--timeseries", timeseries,
                       "write the run's time series (collected, robots per state, pheromones, "
                       "clusters) to a CSV file (- = standard output)")
          ->check(path_given());
  command
      ->add_option("--timeseries-every", run.timeseries_every_s,
                   "time series interval in simulated seconds (default 10)")
      ->check(CLI::Range(1.0e-3, 1.0e7));
  command->callback([&, events_option, replay_option, timeseries_option] {
    if (events_option->count()) run.events_csv = events;
    if (replay_option->count()) run.replay_html = replay;
    if (timeseries_option->count()) run.timeseries_csv = timeseries;
    status = sf::run_command(run);
  });
}

void add_frames_command(CLI::App& app, sf::ConfigSource& source, sf::FramesOptions& frames,
                        int& status) {
  CLI::App* command =
      app.add_subcommand("frames", "render the arena at given times to PNG and SVG (cairo)");
  add_config_source(*command, source);
  command->add_option("--seed", source.seed, "root seed (overrides run.seed)")
      ->check(integer_in(0, INT64_MAX));
  command->add_option("--at", frames.at, "times, e.g. 0.25m,1.25m,2m,30s (units s, m/min, h)")
      ->required();
  command->add_option("--out", frames.out_dir, "output directory (created if missing)")
      ->required()
      ->check(path_given("a directory name"));
  command->add_option("--width", frames.width_px, "image side in pixels (64..8192, default 800)");
  command->add_option("--hide", frames.hide, "layers to leave out, e.g. trails,heatmap");
  command->callback([&] {
    const sf::SimConfig config = sf::resolve_config(source);
    sf::check_output_dir("--out", frames.out_dir);
    if (!source.file.empty())
      sf::check_distinct_paths({{"the experiment file", source.file}}, {},
                               {{"--out", frames.out_dir}});
    status = sf::frames_command(config, frames, std::cout, std::cerr);
  });
}

void add_sweep_command(CLI::App& app, sf::SweepOptions& sweep, int& status) {
  CLI::App* command =
      app.add_subcommand("sweep", "run a sweep file into a result store (resumable)");
  command->add_option("file", sweep.file, "sweep file (TOML)")->required()->check(existing_file());
  command->add_option("--db", sweep.db, "result store (SQLite), created if missing")
      ->required()
      ->check(path_given());
  command->add_option("-j,--jobs", sweep.jobs, "worker threads (default: all cores)")
      ->check(integer_in(0, 1024));
  command->add_option("--replicates", sweep.replicates, "replicates per cell (overrides the file)")
      ->check(integer_in(1, 1'000'000));
  command->add_option("--set", sweep.sets, "override a base key, e.g. --set run.max_time_s=4000")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  command->add_flag("--force-new-sweep", sweep.force_new_sweep,
                    "add this sweep to a store that holds a different one");
  command->add_flag("--allow-other-build", sweep.allow_other_build,
                    "resume a sweep whose runs another build of swarmforage wrote");
  command->add_flag("-q,--quiet", sweep.quiet, "no progress output");
  command->add_flag("-n,--dry-run", sweep.dry_run,
                    "print the run matrix, the runs already stored and the work left; write "
                    "nothing");
  command->callback([&] {
    status = sf::mpi_launched() && !sweep.dry_run ? sf::run_mpi_sweep_command(sweep)
                                                  : sf::run_sweep_command(sweep);
  });
}

// --- evolve (issue 8) ---
void add_evolve_command(CLI::App& app, sf::EvolveOptions& evolve, int& status) {
  CLI::App* command = app.add_subcommand(
      "evolve", "evolve controller parameters with a genetic algorithm (resumable)");
  command->add_option("file", evolve.file, "evolve file (TOML)")
      ->required()
      ->check(existing_file());
  command->add_option("--db", evolve.db, "checkpoint store (SQLite), created if missing")
      ->required()
      ->check(path_given());
  command->add_option("-j,--jobs", evolve.jobs, "threads (per rank under MPI; default: all cores)")
      ->check(integer_in(0, 1024));
  command->add_option("--generations", evolve.generations,
                      "generations in all, the initial one included (overrides the file)");
  command->add_option("--population", evolve.population, "genomes per generation");
  command->add_option("--trials", evolve.trials, "runs (seeds) per genome");
  command->add_option("--seed", evolve.seed, "GA seed (overrides [evolve] seed)")
      ->check(integer_in(0, INT64_MAX));
  command->add_option("--set", evolve.sets, "override a base key, e.g. --set run.max_time_s=900")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  command->add_option("--best-out", evolve.best_out, "also write the best genome (TOML) here")
      ->check(path_given());
  command->add_flag("--force-new-evolution", evolve.force_new_evolution,
                    "add this evolution to a store that holds a different one");
  command->add_flag("-q,--quiet", evolve.quiet, "no per-generation progress");
  command->callback([&] {
    status =
        sf::mpi_launched() ? sf::run_mpi_evolve_command(evolve) : sf::run_evolve_command(evolve);
  });
}
// --- end evolve ---

void add_export_command(CLI::App& app, sf::ExportOptions& options, int& status) {
  CLI::App* command = app.add_subcommand("export", "write every table of a result store as CSV");
  command
      ->add_option("db,--db", options.db,
                   "result store (SQLite), positional or --db STORE as for sweep")
      ->required()
      ->check(path_given());
  command->add_option("--csv", options.csv_dir, "output directory")
      ->required()
      ->check(path_given("a directory name"));
  command->callback([&] { status = sf::run_export_command(options); });
}

/// A folder of the installed share/swarmforage/ beside the binary (bin/../share/swarmforage/),
/// else the source tree's (a build that is run where it was built).
std::string resource_dir(const std::string& name) {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const auto installed = exe.parent_path().parent_path() / "share" / "swarmforage" / name;
    if (std::filesystem::is_directory(installed, error)) return installed.string();
  }
  return std::string(SF_SOURCE_DIR) + "/" + name;
}

std::string analysis_dir() {
  if (const char* dir = std::getenv("SWARMFORAGE_ANALYSIS")) return dir;
  return resource_dir("analysis");
}

void add_report_command(CLI::App& app, sf::ReportOptions& options, int& status) {
  CLI::App* command =
      app.add_subcommand("report", "figures and tables of the paper from a result store (Python)");
  command
      ->add_option("db,--db", options.db,
                   "result store (SQLite), positional or --db STORE as for sweep")
      ->required()
      ->check(path_given());
  command->add_option("--out", options.out_dir, "output directory")
      ->required()
      ->check(path_given("a directory name"));
  command
      ->add_option("--sweep", options.sweeps,
                   "sweep name or id (default: the only one); repeat it for one report of "
                   "several sweeps")
      ->check(path_given("a sweep name or id"));
  command->add_option("--t-test", options.t_test, "welch (default) or student")
      ->check(member_of({"welch", "student"}));
  command->add_option("--style", options.style, "matplotlib style file for the figures")
      ->check(path_given("a style file"));
  command->callback([&] {
    options.analysis_dir = analysis_dir();
    status = sf::run_report_command(options);
  });
}

void add_fidelity_command(CLI::App& app, sf::FidelityBenchOptions& options, int& status) {
  CLI::App* command = app.add_subcommand(
      "bench-fidelity",
      "compare CPFA with measured ARGoS runs (pickup deciles, state shares, last pickup)");
  options.data_dir = resource_dir("data/argos");
  command
      ->add_option("--data", options.data_dir,
                   "reference suite: a folder with manifest.toml (default: data/argos)")
      ->check(path_given());
  command
      ->add_option("--reference", options.reference_csv,
                   "compare only the last-pickup times of this CSV, default setup")
      ->check(path_given());
  command->add_option("--runs", options.runs, "seeds per configuration (default 100)")
      ->check(integer_in(2, 100000));
  command->add_option("--first-seed", options.first_seed, "first seed (default 1001)")
      ->check(integer_in(0, INT64_MAX - 100000));
  command->add_option("-j,--jobs", options.jobs, "threads (default: all cores)")
      ->check(integer_in(0, 1024));
  command->add_option("--set", options.sets, "override a key in every run, e.g. an option")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  command->add_option("--only", options.only, "configurations to run (default: all)")
      ->allow_extra_args(false);
  command->add_option("--resamples", options.resamples, "bootstrap resamples (default 2000)")
      ->check(integer_in(100, 1'000'000));
  command->callback([&] { status = sf::run_fidelity_bench(options); });
}

void add_import_argos_command(CLI::App& app, sf::ImportArgosOptions& options, int& status) {
  CLI::App* command = app.add_subcommand(
      "import-argos",
      "convert a CPFA-ARGoS (or ARPC authors') XML experiment file to an experiment file (TOML "
      "on stdout; what cannot be mapped is listed on stderr)");
  command->add_option("file", options.file, "ARGoS experiment file (.argos / .xml)")
      ->required()
      ->check(path_given());
  command->callback([&] { status = sf::run_import_argos_command(options); });
}

/// "swarmforage bogus ..." names the unknown command (CLI11 says "A subcommand is required").
bool reject_unknown_command(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  std::string names;
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    if (command->check_name(argv[1])) return false;
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  std::fprintf(stderr, "swarmforage: unknown command '%s' (expected one of %s; see --help)\n",
               sf::quote_input(argv[1]).c_str(), names.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"swarmforage: fast, deterministic central-place foraging swarm simulator"};
  const sf::BuildInfo& build = sf::build_info();
  app.set_version_flag("--version",
                       fmt::format("{}\nflags: {}", sf::describe_build(build), build.flags));
  app.require_subcommand(1);
  int status = 0;
  sf::RunOptions run;
  add_run_command(app, run, status);
  sf::ConfigSource frames_source;
  sf::FramesOptions frames;
  add_frames_command(app, frames_source, frames, status);
  sf::SweepOptions sweep;
  add_sweep_command(app, sweep, status);
  sf::EvolveOptions evolve;
  add_evolve_command(app, evolve, status);
  sf::ExportOptions export_options;
  add_export_command(app, export_options, status);
  sf::ReportOptions report;
  add_report_command(app, report, status);
  sf::FidelityBenchOptions fidelity;
  add_fidelity_command(app, fidelity, status);
  sf::ImportArgosOptions import_argos;
  add_import_argos_command(app, import_argos, status);
  if (reject_unknown_command(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "swarmforage: %s (see --help)\n", sf::error_line(e.what()).c_str());
    return 2;
  } catch (const sf::ConfigError& e) {
    std::fprintf(stderr, "swarmforage: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmforage: error: %s\n", sf::error_line(e.what()).c_str());
    return 1;
  }
  return status;
}
