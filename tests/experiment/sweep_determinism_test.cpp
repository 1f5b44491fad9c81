// End-to-end sweeps through the real simulator: thread count never changes the store.
#include <gtest/gtest.h>

#include <string>

#include "cli/sweep_command.h"
#include "sim/simulation.h"
#include "store/export.h"
#include "store_test_support.h"
#include "sweep/sweep.h"

namespace sf {
namespace {

using testing_support::query_int;
using testing_support::query_text;
using testing_support::ScratchDir;

/// Small and fast: 4 robots, a 4 m arena, a few resources, 2 simulated minutes.
constexpr const char* kTinySweep = R"([swarm]
robots = 4
[arena]
size_m = 4
[run]
max_time_s = 120
[sweep]
seed = 5
replicates = 3
[sweep.axes]
"resources.count" = [3, 6]
"resources.distribution" = ["random", "powerlaw"]
)";

SweepOptions tiny_options(const std::string& file, const std::string& db, int jobs) {
  SweepOptions options;
  options.file = file;
  options.db = db;
  options.jobs = jobs;
  options.quiet = true;
  return options;
}

TEST(SweepDeterminism, OneAndFourThreadsGiveIdenticalStores) {
  ScratchDir dir;
  const std::string file = dir.file("tiny.toml");
  testing_support::write_text(file, kTinySweep);
  SweepOptions options = tiny_options(file, dir.file("one.sqlite"), 1);
  ASSERT_EQ(run_sweep_command(options), 0);
  options.db = dir.file("four.sqlite");
  options.jobs = 4;
  ASSERT_EQ(run_sweep_command(options), 0);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM runs WHERE status = 'done'"), 12);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM milestones"), 12 * 20);
  const std::string one = dump_store(dir.file("one.sqlite"), {"wall_s"});
  const std::string four = dump_store(dir.file("four.sqlite"), {"wall_s"});
  EXPECT_EQ(one, four);
  EXPECT_NE(dump_store(dir.file("one.sqlite"), {}), one);  // wall_s really was left out
}

TEST(SweepDeterminism, StoredRunsMatchDirectSimulation) {
  ScratchDir dir;
  const std::string file = dir.file("tiny.toml");
  testing_support::write_text(file, kTinySweep);
  SweepOptions options = tiny_options(file, dir.file("store.sqlite"), 2);
  ASSERT_EQ(run_sweep_command(options), 0);
  const SweepSpec spec = load_sweep_file(file);
  for (const std::int64_t index : {0, 7, 11}) {
    const SweepRun run = sweep_run(spec, index);
    const RunResult direct = simulate(run.config);
    const std::string where = " FROM runs WHERE run_index = " + std::to_string(index);
    EXPECT_EQ(query_int(options.db, "SELECT seed" + where), run.config.run.seed);
    EXPECT_EQ(query_int(options.db, "SELECT collected" + where), direct.collected);
    EXPECT_EQ(query_int(options.db, "SELECT picked_up" + where), direct.picked_up);
    EXPECT_EQ(query_text(options.db, "SELECT sim_time_s" + where), format_real(direct.sim_time_s));
    EXPECT_EQ(query_int(options.db,
                        "SELECT COUNT(*) FROM pickups WHERE run_id = " + std::to_string(index + 1)),
              direct.picked_up);
  }
}

}  // namespace
}  // namespace sf
