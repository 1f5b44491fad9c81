#include "cli/mpi_sweep.h"

#include <fmt/format.h>

#include <functional>
#include <optional>

#include "cluster/mpi_codec.h"
#include "cluster/mpi_farm.h"
#include "sim/simulation.h"
#include "sim/timeseries.h"

namespace sf {

namespace {

/// What a worker needs to rebuild the sweep exactly as rank 0 loaded it.
struct SweepJob {
  std::string file_path;
  std::string file_text;
  std::vector<std::string> sets;
  std::optional<std::int64_t> replicates;
  std::string sweep_hash;
};

std::string encode_job(const SweepJob& job) {
  ByteWriter out;
  out.str(job.file_path);
  out.str(job.file_text);
  write_strings(out, job.sets);
  out.u8(job.replicates ? 1 : 0);
  out.zigzag(job.replicates.value_or(0));
  out.str(job.sweep_hash);
  return to_message(out);
}

SweepJob decode_job(std::string_view bytes) {
  return read_message(bytes, "sweep job", [](ByteReader& in) {
    SweepJob job;
    job.file_path = in.str();
    job.file_text = in.str();
    job.sets = read_strings(in);
    const bool have_replicates = in.u8() != 0;
    const std::int64_t replicates = in.zigzag();
    if (have_replicates) job.replicates = replicates;
    job.sweep_hash = in.str();
    return job;
  });
}

/// Worker side: parse the sweep once per round; a task is one run of the matrix.
TaskFn sweep_task_fn(const std::string& payload) {
  const SweepJob job = decode_job(payload);
  auto spec = std::make_shared<const SweepSpec>(
      parse_sweep_text(job.file_text, job.file_path, {job.sets, job.replicates}));
  if (sweep_hash(*spec) != job.sweep_hash)
    throw MpiError(
        fmt::format("{}: this rank resolves the sweep to hash {}, rank 0 to {} "
                    "(different swarmforage builds?)",
                    job.file_path, sweep_hash(*spec), job.sweep_hash));
  return [spec](std::int64_t run_index) {
    const SweepRun run = sweep_run(*spec, run_index);
    const auto start = std::chrono::steady_clock::now();
    RunResult result;
    std::string error;
    try {
      result = simulate_with_timeseries(run.config, spec->timeseries_every_s);
    } catch (const std::exception& e) {
      result = RunResult{};
      error = *e.what() ? e.what() : "simulation failed";
    }
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    result.wall_s = wall.count();
    return encode_run(result, error);
  };
}

/// Rank 0 side: run_sweep_runs' contract on the farm.
class FarmSweepRunner {
 public:
  FarmSweepRunner(TaskRunner& farm, const SweepOptions& options) : farm_(farm), options_(options) {}

  RunnerStats operator()(const SweepSpec& spec, const std::vector<std::int64_t>& pending,
                         const RunnerOptions& runner,
                         const std::function<void(FinishedRun&&)>& on_finished,
                         const std::function<void()>& on_idle) {
    if (!options_.quiet)
      fmt::print(stderr, "{}: MPI: {}; rank 0 writes {}\n", spec.name, farm_.describe(),
                 quote_input(options_.db));
    const SweepJob job{spec.file_path, spec.file_text, options_.sets, options_.replicates,
                       sweep_hash(spec)};
    RoundCallbacks callbacks;
    callbacks.stop = runner.stop;
    callbacks.idle_period = runner.idle_period;
    callbacks.on_idle = on_idle;
    callbacks.on_output = [&](TaskOutput&& output) {
      FinishedRun finished;
      finished.run = sweep_run(spec, output.task);
      if (output.error.empty()) {
        EncodedRun decoded = decode_run(output.bytes);
        finished.result = std::move(decoded.result);
        finished.error = std::move(decoded.error);
      } else {
        finished.error = output.error;
      }
      on_finished(std::move(finished));
    };
    const RoundStats stats = farm_.run_round(encode_job(job), pending, callbacks);
    return {stats.finished, stats.stopped};
  }

 private:
  TaskRunner& farm_;
  const SweepOptions& options_;
};

}  // namespace

int run_mpi_sweep_command(const SweepOptions& options) {
  return run_mpi_job(options.jobs, sweep_task_fn, [&](TaskRunner* farm) {
    SweepOptions command = options;
    if (farm == nullptr) {  // a single rank (e.g. mpirun -np 1): the threaded sweep
      command.run_runs = run_sweep_runs;
      return run_sweep_command(command);
    }
    FarmSweepRunner runner(*farm, options);
    command.jobs = std::max(farm->slots(), 1);
    command.run_runs = std::ref(runner);
    return run_sweep_command(command);
  });
}

}  // namespace sf
