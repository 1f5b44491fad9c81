// MPI messages and launch detection: a real run's result survives the round trip bit for bit,
// damaged messages are rejected, and MPI is only considered launched by a launcher.
#include "cluster/mpi_codec.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "cluster/mpi_env.h"
#include "cluster/mpi_tasks.h"
#include "sim/simulation.h"
#include "sim/timeseries.h"

namespace sf {
namespace {

RunResult small_run() {
  SimConfig config;
  config.swarm.robots = 4;
  config.arena.size_m = 4.0;
  config.resources.count = 6;
  config.run.max_time_s = 400.0;
  config.run.seed = 17;
  RunResult result = simulate_with_timeseries(config, 20.0);
  result.wall_s = 0.123;
  result.extras = {{"clusters", 3.0}, {"merges", 0.5}};
  return result;
}

TEST(MpiCodec, RunResultRoundTripsExactly) {
  const RunResult original = small_run();
  ASSERT_GT(original.events.size(), 0u);
  const EncodedRun decoded = decode_run(encode_run(original, ""));
  EXPECT_TRUE(decoded.error.empty());
  const RunResult& r = decoded.result;
  EXPECT_EQ(r.seed, original.seed);
  EXPECT_EQ(r.collected, original.collected);
  EXPECT_EQ(r.picked_up, original.picked_up);
  EXPECT_EQ(r.ticks, original.ticks);
  EXPECT_EQ(r.sim_time_s, original.sim_time_s);
  EXPECT_EQ(r.wall_s, original.wall_s);
  EXPECT_EQ(r.pickup_milestones_s, original.pickup_milestones_s);
  EXPECT_EQ(r.delivery_milestones_s, original.delivery_milestones_s);
  EXPECT_EQ(r.last_pickup_s, original.last_pickup_s);
  EXPECT_EQ(r.completion_s, original.completion_s);
  EXPECT_EQ(r.extras, original.extras);
  ASSERT_GT(original.timeseries.samples.size(), 2u);
  EXPECT_EQ(r.timeseries, original.timeseries);
  ASSERT_EQ(r.events.size(), original.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_EQ(r.events[i].time_s, original.events[i].time_s);
    EXPECT_EQ(r.events[i].kind, original.events[i].kind);
    EXPECT_EQ(r.events[i].robot, original.events[i].robot);
    EXPECT_EQ(r.events[i].resource, original.events[i].resource);
    EXPECT_EQ(r.events[i].position.x, original.events[i].position.x);
    EXPECT_EQ(r.events[i].position.y, original.events[i].position.y);
  }
  EXPECT_EQ(decode_run(encode_run(RunResult{}, "boom")).error, "boom");
}

TEST(MpiCodec, DamagedMessagesAreRejected) {
  const std::string bytes = encode_run(small_run(), "");
  EXPECT_THROW(decode_run(bytes.substr(0, bytes.size() - 1)), MpiError);
  EXPECT_THROW(decode_run(bytes + "x"), MpiError);
  std::string foreign = bytes;
  foreign[0] = 99;  // unknown version
  EXPECT_THROW(decode_run(foreign), MpiError);
}

MpiLaunch launch_with(const std::map<std::string, std::string>& env) {
  return detect_mpi_launch([&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

TEST(MpiEnv, OnlyLaunchersCountAsMpi) {
  EXPECT_FALSE(launch_with({}).launched);
  EXPECT_FALSE(launch_with({{"SLURM_PROCID", "0"}, {"SLURM_JOB_ID", "5"}}).launched)
      << "a batch script without srun is not an MPI launch";
  const MpiLaunch ompi = launch_with({{"OMPI_COMM_WORLD_SIZE", "3"}});
  EXPECT_TRUE(ompi.launched);
  EXPECT_EQ(ompi.declared_size, 3);
  EXPECT_TRUE(launch_with({{"PMIX_RANK", "1"}}).launched);
  EXPECT_EQ(launch_with({{"PMI_RANK", "0"}, {"PMI_SIZE", "4"}}).declared_size, 4);
  EXPECT_FALSE(launch_with({{"PMI_RANK", "0"}}).launched);
  const MpiLaunch srun =
      launch_with({{"SLURM_PROCID", "2"}, {"SLURM_STEP_ID", "0"}, {"SLURM_STEP_NUM_TASKS", "8"}});
  EXPECT_TRUE(srun.launched);
  EXPECT_EQ(srun.declared_size, 8);
  EXPECT_EQ(launch_with({{"PMIX_RANK", "0"}, {"SLURM_STEP_ID", "1"}, {"SLURM_STEP_NUM_TASKS", "6"}})
                .declared_size,
            6);
}

TEST(MpiTasks, ThreadRunnerDeliversEveryTaskOnceAndHonoursStop) {
  ThreadTaskRunner runner(2, [](const std::string& payload) {
    return [payload](std::int64_t task) {
      if (task == 7) throw std::runtime_error("seven");
      return payload + std::to_string(task * task);
    };
  });
  std::vector<std::int64_t> tasks;
  for (std::int64_t t = 0; t < 40; ++t) tasks.push_back(t);
  std::map<std::int64_t, TaskOutput> seen;
  RoundCallbacks callbacks;
  callbacks.on_output = [&](TaskOutput&& output) {
    EXPECT_TRUE(seen.emplace(output.task, output).second) << output.task;
  };
  const RoundStats stats = runner.run_round("p", tasks, callbacks);
  EXPECT_EQ(stats.finished, 40);
  EXPECT_FALSE(stats.stopped);
  ASSERT_EQ(seen.size(), 40u);
  EXPECT_EQ(seen[6].bytes, "p36");
  EXPECT_EQ(seen[7].error, "seven");

  std::atomic<bool> stop{false};
  std::int64_t delivered = 0;
  callbacks.stop = &stop;
  callbacks.on_output = [&](TaskOutput&&) {
    if (++delivered == 3) stop = true;
  };
  const RoundStats stopped = runner.run_round("p", tasks, callbacks);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_LT(stopped.finished, 40);
  EXPECT_EQ(stopped.finished, delivered);
}

}  // namespace
}  // namespace sf
