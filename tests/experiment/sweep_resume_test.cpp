// Resume, refusal of a different sweep, and bad input through run_sweep_command.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/sweep_command.h"
#include "store/export.h"
#include "store/store_sqlite.h"
#include "store_test_support.h"

namespace sf {
namespace {

using testing_support::query_int;
using testing_support::query_text;
using testing_support::read_text;
using testing_support::ScratchDir;
using testing_support::write_text;
namespace fs = std::filesystem;

constexpr const char* kTinySweep = R"([swarm]
robots = 4
[arena]
size_m = 4
[run]
max_time_s = 100
[sweep]
name = "tiny"
seed = 11
replicates = 4
[sweep.axes]
"resources.count" = [3, 5]
)";

SweepOptions tiny_options(const ScratchDir& dir) {
  write_text(dir.file("tiny.toml"), kTinySweep);
  SweepOptions options;
  options.file = dir.file("tiny.toml");
  options.db = dir.file("store.sqlite");
  options.jobs = 2;
  options.quiet = true;
  return options;
}

void delete_runs(const std::string& db_path, const std::string& run_ids) {
  SqliteDb db(db_path, SqliteDb::Mode::kReadWriteCreate);
  for (const char* table : {"milestones", "pickups", "deliveries", "runs"})
    db.exec(std::string("DELETE FROM ") + table + " WHERE run_id IN (" + run_ids + ")");
}

TEST(SweepResume, SkipsDoneRunsAndRunsTheRest) {
  ScratchDir dir;
  const SweepOptions options = tiny_options(dir);
  ASSERT_EQ(run_sweep_command(options), 0);
  const std::string complete = dump_store(options.db, {"wall_s"});
  const std::string kept_wall =
      query_text(options.db,
                 "SELECT group_concat(wall_s, ' ') FROM (SELECT wall_s FROM runs "
                 "WHERE run_id NOT IN (2, 5, 7) ORDER BY run_id)");
  delete_runs(options.db, "2, 5, 7");  // as if they had been in flight when it was killed
  ASSERT_EQ(query_int(options.db, "SELECT COUNT(*) FROM runs"), 5);

  ASSERT_EQ(run_sweep_command(options), 0);
  EXPECT_EQ(dump_store(options.db, {"wall_s"}), complete);
  // The surviving runs were not run again: their wall times are untouched.
  EXPECT_EQ(query_text(options.db,
                       "SELECT group_concat(wall_s, ' ') FROM (SELECT wall_s FROM "
                       "runs WHERE run_id NOT IN (2, 5, 7) ORDER BY run_id)"),
            kept_wall);
  const std::string everything = dump_store(options.db, {});
  ASSERT_EQ(run_sweep_command(options), 0);  // nothing left to do
  EXPECT_EQ(dump_store(options.db, {}), everything);
}

TEST(SweepResume, DifferentSweepIsRefusedUnlessForced) {
  ScratchDir dir;
  SweepOptions options = tiny_options(dir);
  ASSERT_EQ(run_sweep_command(options), 0);
  const std::string before = dump_store(options.db, {});
  options.sets = {"run.max_time_s=60"};
  EXPECT_EQ(run_sweep_command(options), 2);
  EXPECT_EQ(dump_store(options.db, {}), before);
  options.sets = {};
  options.replicates = 2;
  EXPECT_EQ(run_sweep_command(options), 2);
  EXPECT_EQ(dump_store(options.db, {}), before);

  options.force_new_sweep = true;
  ASSERT_EQ(run_sweep_command(options), 0);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM sweeps"), 2);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM runs WHERE sweep_id = 2"), 4);
  EXPECT_EQ(query_int(options.db, "SELECT MIN(run_id) FROM runs WHERE sweep_id = 2"), 9);
  // Both sweeps are now in the store, so either resumes without --force-new-sweep.
  options.force_new_sweep = false;
  EXPECT_EQ(run_sweep_command(options), 0);
  options.replicates.reset();
  EXPECT_EQ(run_sweep_command(options), 0);
  EXPECT_EQ(query_int(options.db, "SELECT COUNT(*) FROM runs"), 12);
}

/// A store's runs by (cell, replicate), everything but ids and wall time, and their events.
std::string runs_by_cell(const std::string& db) {
  return query_text(db,
                    "SELECT group_concat(line, ';') FROM (SELECT cell_index || ',' || replicate "
                    "|| ',' || seed || ',' || config_hash || ',' || status || ',' || sim_time_s "
                    "|| ',' || collected || ',' || COALESCE(completion_s, '-') || ',' || extras "
                    "AS line FROM runs ORDER BY cell_index, replicate)") +
         query_text(db,
                    "SELECT group_concat(line, ';') FROM (SELECT r.cell_index || ',' || "
                    "r.replicate || ',' || m.kind || ',' || m.fraction || ',' || "
                    "COALESCE(m.time_s, '-') AS line FROM milestones m JOIN runs r USING "
                    "(run_id) ORDER BY r.cell_index, r.replicate, m.kind, m.fraction)") +
         query_text(db,
                    "SELECT group_concat(line, ';') FROM (SELECT r.cell_index || ',' || "
                    "r.replicate || ',' || p.idx || ',' || p.time_s AS line FROM pickups p JOIN "
                    "runs r USING (run_id) ORDER BY r.cell_index, r.replicate, p.idx)");
}

TEST(SweepResume, MoreReplicatesExtendTheStoredSweep) {
  ScratchDir dir;
  SweepOptions options = tiny_options(dir);
  options.replicates = 2;
  ASSERT_EQ(run_sweep_command(options), 0);  // sweep 1: 2 cells x 2 replicates, run ids 1-4
  const std::string kept_wall =
      query_text(options.db,
                 "SELECT group_concat(wall_s, ' ') FROM (SELECT wall_s FROM runs ORDER BY "
                 "cell_index, replicate)");
  SweepOptions other = options;  // sweep 2 takes the next run ids (5-8)
  other.sets = {"run.max_time_s=60"};
  other.force_new_sweep = true;
  ASSERT_EQ(run_sweep_command(other), 0);

  options.replicates = 4;
  ASSERT_EQ(run_sweep_command(options), 0);
  const std::string db = options.db;
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM sweeps"), 2);
  EXPECT_EQ(query_int(db, "SELECT replicates FROM sweeps WHERE sweep_id = 1"), 4);
  EXPECT_EQ(query_int(db, "SELECT total_runs FROM sweeps WHERE sweep_id = 1"), 8);
  EXPECT_EQ(query_int(db, "SELECT first_run_id FROM sweeps WHERE sweep_id = 1"), 9);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM runs WHERE sweep_id = 1 AND status = 'done'"), 8);
  EXPECT_EQ(
      query_int(db, "SELECT COUNT(*) FROM runs WHERE sweep_id = 2 AND run_id BETWEEN 5 AND 8"), 4);
  // Every run sits where a 4-replicate sweep puts it, and the first two replicates were kept
  // (their wall times are untouched), not run again.
  EXPECT_EQ(query_int(db,
                      "SELECT COUNT(*) FROM runs JOIN sweeps USING (sweep_id) WHERE sweep_id = 1 "
                      "AND (run_index != cell_index * 4 + replicate OR run_id != first_run_id + "
                      "run_index)"),
            0);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM milestones WHERE run_id BETWEEN 1 AND 4"), 0);
  EXPECT_EQ(query_text(db,
                       "SELECT group_concat(wall_s, ' ') FROM (SELECT wall_s FROM runs WHERE "
                       "sweep_id = 1 AND replicate < 2 ORDER BY cell_index, replicate)"),
            kept_wall);

  // The same as a sweep of 4 replicates from the start, run for run.
  SweepOptions direct = options;
  direct.db = dir.file("direct.sqlite");
  ASSERT_EQ(run_sweep_command(direct), 0);
  SqliteDb(db, SqliteDb::Mode::kReadWriteCreate)
      .exec(
          "DELETE FROM milestones WHERE run_id IN (SELECT run_id FROM runs WHERE sweep_id = 2);"
          "DELETE FROM pickups WHERE run_id IN (SELECT run_id FROM runs WHERE sweep_id = 2);"
          "DELETE FROM runs WHERE sweep_id = 2");
  EXPECT_EQ(runs_by_cell(db), runs_by_cell(direct.db));
  EXPECT_EQ(query_text(db, "SELECT sweep_hash FROM sweeps WHERE sweep_id = 1"),
            query_text(direct.db, "SELECT sweep_hash FROM sweeps"));

  // Resuming it is a no-op; fewer replicates than stored are refused, the store untouched.
  const std::string everything = dump_store(db, {});
  ASSERT_EQ(run_sweep_command(options), 0);
  EXPECT_EQ(dump_store(db, {}), everything);
  options.replicates = 3;
  EXPECT_EQ(run_sweep_command(options), 2);
  EXPECT_EQ(dump_store(db, {}), everything);
}

TEST(SweepResume, BadInputWritesNoStore) {
  ScratchDir dir;
  SweepOptions options = tiny_options(dir);
  const std::string good = kTinySweep;
  const auto expect_refused = [&](const std::string& text) {
    write_text(options.file, text);
    EXPECT_EQ(run_sweep_command(options), 2) << text;
    EXPECT_FALSE(fs::exists(options.db)) << text;
  };
  expect_refused(good + "\"arena.size\" = [3]\n");
  expect_refused(good + "\"swarm.robots\" = []\n");
  expect_refused(good + "\"swarm.robots\" = [4, 100000]\n");  // a cell fails validation
  write_text(options.file, good);
  options.jobs = -1;
  EXPECT_EQ(run_sweep_command(options), 2);
  options.jobs = 1;
  options.sets = {"swarm.robts=3"};
  EXPECT_EQ(run_sweep_command(options), 2);
  options.sets = {};
  options.replicates = 0;
  EXPECT_EQ(run_sweep_command(options), 2);
  options.replicates.reset();
  options.file = dir.file("missing.toml");
  EXPECT_EQ(run_sweep_command(options), 2);
  EXPECT_FALSE(fs::exists(options.db));

  options.file = dir.file("tiny.toml");
  write_text(options.db, "precious notes, not a database\n");
  EXPECT_EQ(run_sweep_command(options), 2);
  EXPECT_EQ(read_text(options.db), "precious notes, not a database\n");
}

}  // namespace
}  // namespace sf
