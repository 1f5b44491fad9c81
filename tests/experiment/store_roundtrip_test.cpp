#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/hash.h"
#include "store/store.h"
#include "store_test_support.h"
#include "sweep/sweep.h"

namespace sf {
namespace {

using testing_support::query_int;
using testing_support::query_text;
using testing_support::ScratchDir;

constexpr const char* kSweep = R"([arena]
size_m = 5
[sweep]
replicates = 2
[sweep.axes]
"resources.count" = [4, 8]
"swarm.algorithm" = ["cpfa", "gpfa"]
)";

RunResult sample_result(std::int64_t seed) {
  RunResult r;
  r.seed = seed;
  r.resources = 4;
  r.sim_time_s = 12.5;
  r.ticks = 200;
  auto event = [](double t, EventKind kind, int robot, int resource) {
    return ResourceEvent{t, kind, robot, resource, Vec2(0.5 * robot, -0.25 * resource)};
  };
  r.events = {event(1.5, EventKind::kPickup, 0, 2), event(2.0, EventKind::kPickup, 1, 0),
              event(3.0, EventKind::kDelivery, 0, 2), event(7.25, EventKind::kPickup, 0, 3),
              event(9.5, EventKind::kDelivery, 1, 0)};
  r.picked_up = 3;
  r.collected = 2;
  r.pickup_milestones_s = compute_milestones(r.pickup_times_s(), r.resources);
  r.delivery_milestones_s = compute_milestones(r.delivery_times_s(), r.resources);
  r.last_pickup_s = 7.25;
  r.wall_s = 0.125;
  r.extras = {{"clusters", 3.0}, {"mean_size", 2.5}};
  return r;
}

std::string sql_type_of(FieldKind kind) {
  if (kind == FieldKind::kReal) return "real";
  return kind == FieldKind::kChoice || kind == FieldKind::kText ? "text" : "integer";
}

TEST(StoreRoundTrip, RunRowHoldsEveryConfigKeyTyped) {
  ScratchDir dir;
  const std::string db = dir.file("store.sqlite");
  const SweepSpec spec = parse_sweep_text(kSweep, "rt.toml");
  const SweepRun run = sweep_run(spec, 5);  // cell 2 = (8, cpfa), replicate 1
  const RunResult result = sample_result(run.config.run.seed);
  {
    ResultStore store(db);
    const StoredSweep sweep = store.add_sweep(make_sweep_record(spec));
    EXPECT_EQ(sweep.first_run_id, 1);
    EXPECT_TRUE(store.write_run(sweep, run, result));
  }
  EXPECT_EQ(query_text(db, "PRAGMA journal_mode"), "wal");
  EXPECT_EQ(query_text(db, "SELECT value FROM meta WHERE key = 'schema_version'"), "2");
  EXPECT_EQ(query_int(db, "SELECT run_id FROM runs"), 6);
  EXPECT_EQ(query_int(db, "SELECT run_index FROM runs"), 5);
  EXPECT_EQ(query_int(db, "SELECT cell_index FROM runs"), 2);
  EXPECT_EQ(query_int(db, "SELECT replicate FROM runs"), 1);
  EXPECT_EQ(query_int(db, "SELECT seed FROM runs"), run.config.run.seed);
  EXPECT_EQ(query_text(db, "SELECT config_hash FROM runs"), hex64(config_hash(run.config)));
  EXPECT_EQ(query_text(db, "SELECT status FROM runs"), "done");
  EXPECT_EQ(query_text(db, "SELECT sim_time_s FROM runs"), "12.5");
  EXPECT_EQ(query_int(db, "SELECT collected FROM runs"), 2);
  EXPECT_EQ(query_int(db, "SELECT picked_up FROM runs"), 3);
  EXPECT_EQ(query_text(db, "SELECT last_pickup_s FROM runs"), "7.25");
  EXPECT_EQ(query_text(db, "SELECT completion_s FROM runs"), "NULL");
  EXPECT_EQ(query_text(db, "SELECT wall_s FROM runs"), "0.125");
  EXPECT_EQ(query_text(db, "SELECT extras FROM runs"), R"({"clusters": 3.0, "mean_size": 2.5})");
  for (const auto& entry : config_entries(run.config)) {
    const std::string column = sql_identifier(entry.key);
    EXPECT_EQ(query_text(db, "SELECT typeof(" + column + ") FROM runs"), sql_type_of(entry.kind))
        << entry.key;
    if (entry.kind == FieldKind::kChoice || entry.kind == FieldKind::kInteger ||
        (entry.kind == FieldKind::kText && !entry.text.empty())) {
      EXPECT_EQ(query_text(db, "SELECT " + column + " FROM runs"), entry.text) << entry.key;
    }
  }
  EXPECT_EQ(query_text(db, R"(SELECT "swarm.algorithm" FROM runs)"), "cpfa");
  EXPECT_EQ(query_int(db, R"(SELECT "resources.count" FROM runs)"), 8);
  EXPECT_EQ(query_text(db, R"(SELECT "arena.size_m" FROM runs)"), "5.0");
  EXPECT_EQ(query_int(db, R"(SELECT "run.seed" FROM runs)"), run.config.run.seed);
}

TEST(StoreRoundTrip, MilestonesPickupsAndDeliveries) {
  ScratchDir dir;
  const std::string db = dir.file("store.sqlite");
  const SweepSpec spec = parse_sweep_text(kSweep, "rt.toml");
  const SweepRun run = sweep_run(spec, 0);
  const RunResult result = sample_result(run.config.run.seed);
  {
    ResultStore store(db);
    store.write_run(store.add_sweep(make_sweep_record(spec)), run, result);
  }
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM milestones WHERE run_id = 1"), 20);
  for (int k = 1; k <= kMilestoneCount; ++k) {
    const auto sql = [&](const char* kind) {
      return fmt::format("SELECT time_s FROM milestones WHERE kind = '{}' AND fraction = {}", kind,
                         k / 10.0);
    };
    const auto expect = [](const std::optional<double>& t) {
      return t ? format_real(*t) : std::string("NULL");
    };
    EXPECT_EQ(query_text(db, sql("pickup")), expect(result.pickup_milestones_s[k - 1])) << k;
    EXPECT_EQ(query_text(db, sql("delivery")), expect(result.delivery_milestones_s[k - 1])) << k;
  }
  EXPECT_EQ(query_text(db, "SELECT time_s FROM milestones WHERE kind='pickup' AND fraction=0.5"),
            "2.0");
  EXPECT_EQ(query_text(db, "SELECT time_s FROM milestones WHERE kind='pickup' AND fraction=1.0"),
            "NULL");
  EXPECT_EQ(query_text(db,
                       "SELECT group_concat(time_s, ' ') FROM (SELECT time_s FROM pickups "
                       "WHERE run_id = 1 ORDER BY idx)"),
            "1.5 2.0 7.25");
  EXPECT_EQ(query_text(db,
                       "SELECT group_concat(idx, ' ') FROM (SELECT idx FROM deliveries "
                       "ORDER BY idx)"),
            "0 1");
  EXPECT_EQ(query_text(db,
                       "SELECT group_concat(time_s, ' ') FROM (SELECT time_s FROM deliveries "
                       "ORDER BY idx)"),
            "3.0 9.5");
}

TEST(StoreRoundTrip, DoneRunsAreKeptFailedRunsReplaced) {
  ScratchDir dir;
  const std::string db = dir.file("store.sqlite");
  const SweepSpec spec = parse_sweep_text(kSweep, "rt.toml");
  ResultStore store(db);
  const StoredSweep sweep = store.add_sweep(make_sweep_record(spec));
  const SweepRun run0 = sweep_run(spec, 0);
  const SweepRun run3 = sweep_run(spec, 3);
  EXPECT_TRUE(store.write_run(sweep, run0, RunResult{}, "boom \"quoted\""));
  EXPECT_TRUE(store.write_run(sweep, run3, sample_result(run3.config.run.seed)));
  EXPECT_EQ(store.done_runs(sweep.sweep_id), (std::vector<std::int64_t>{3}));
  EXPECT_EQ(query_text(db, "SELECT status FROM runs WHERE run_index = 0"), "failed");
  EXPECT_EQ(query_text(db, "SELECT extras FROM runs WHERE run_index = 0"),
            R"({"error": "boom \"quoted\""})");
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM milestones WHERE run_id = 1"), 0);
  // A retry replaces the failed attempt.
  EXPECT_TRUE(store.write_run(sweep, run0, sample_result(run0.config.run.seed)));
  EXPECT_EQ(query_text(db, "SELECT status FROM runs WHERE run_index = 0"), "done");
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM milestones WHERE run_id = 1"), 20);
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM pickups WHERE run_id = 1"), 3);
  // A done run is never overwritten.
  RunResult other = sample_result(run3.config.run.seed);
  other.sim_time_s = 99.0;
  EXPECT_FALSE(store.write_run(sweep, run3, other));
  EXPECT_EQ(query_text(db, "SELECT sim_time_s FROM runs WHERE run_index = 3"), "12.5");
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM runs"), 2);
  EXPECT_EQ(store.done_runs(sweep.sweep_id), (std::vector<std::int64_t>{0, 3}));
}

TEST(StoreRoundTrip, SweepsPersistAndRunIdsDoNotOverlap) {
  ScratchDir dir;
  const std::string db = dir.file("store.sqlite");
  const SweepSpec first = parse_sweep_text(kSweep, "rt.toml");
  const SweepSpec second = parse_sweep_text(kSweep, "rt.toml", {{"arena.size_m=6"}, 3});
  {
    ResultStore store(db);
    store.add_sweep(make_sweep_record(first));
  }
  ResultStore store(db);
  auto sweeps = store.sweeps();
  ASSERT_EQ(sweeps.size(), 1u);
  EXPECT_EQ(sweeps[0].name, "rt");
  EXPECT_EQ(sweeps[0].sweep_hash, sweep_hash(first));
  EXPECT_EQ(sweeps[0].total_runs, 8);
  const StoredSweep added = store.add_sweep(make_sweep_record(second));
  EXPECT_EQ(added.sweep_id, sweeps[0].sweep_id + 1);
  EXPECT_EQ(added.first_run_id, 1 + 8);
  store.write_run(added, sweep_run(second, 0), RunResult{});
  EXPECT_EQ(query_int(db, "SELECT run_id FROM runs"), 9);
  EXPECT_EQ(query_text(db, "SELECT axes FROM sweeps WHERE sweep_id = 2"), axes_json(second));
  EXPECT_EQ(query_int(db, "SELECT replicates FROM sweeps WHERE sweep_id = 2"), 3);
  EXPECT_EQ(query_text(db, "SELECT base_config FROM sweeps WHERE sweep_id = 2"),
            config_to_toml(second.base));
  EXPECT_EQ(query_text(db, "SELECT file_text FROM sweeps WHERE sweep_id = 1"), kSweep);
}

TEST(StoreRoundTrip, RejectsFilesThatAreNotStores) {
  ScratchDir dir;
  const std::string text_file = dir.file("notes.sqlite");
  testing_support::write_text(text_file, "this is not a database, just some text\n");
  try {
    ResultStore store(text_file);
    FAIL() << "opened a text file";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find(text_file), std::string::npos) << e.what();
  }
  EXPECT_EQ(testing_support::read_text(text_file), "this is not a database, just some text\n");

  const std::string other_db = dir.file("other.sqlite");
  {
    SqliteDb db(other_db, SqliteDb::Mode::kReadWriteCreate);
    db.exec("CREATE TABLE people (name TEXT)");
  }
  EXPECT_THROW(ResultStore store(other_db), StoreError);

  const std::string old_db = dir.file("old.sqlite");
  { ResultStore store(old_db); }
  {
    SqliteDb db(old_db, SqliteDb::Mode::kReadWriteCreate);
    db.exec("UPDATE meta SET value = '0' WHERE key = 'schema_version'");
  }
  EXPECT_THROW(ResultStore store(old_db), StoreError);
}

TEST(StoreRoundTrip, TimeSeriesRowsPerSampleWithTheAlgorithmsStateColumns) {
  ScratchDir dir;
  const std::string db = dir.file("store.sqlite");
  const SweepSpec spec = parse_sweep_text(kSweep, "rt.toml");
  const SweepRun run = sweep_run(spec, 5);
  RunResult result = sample_result(run.config.run.seed);
  result.timeseries.every_s = 5.0;
  result.timeseries.state_names = {"departing", "searching", "returning", "surveying"};
  result.timeseries.samples = {{0.0, 0, 0, 0, 0, 0, 0, 0, {3, 0, 0, 0}},
                               {5.0, 2, 1, 1, 2, 0, 0, 0, {0, 2, 1, 0}},
                               {10.0, 3, 2, 1, 1, 0, 0, 0, {0, 1, 1, 1}},
                               {12.5, 3, 2, 1, 1, 0, 0, 0, {0, 1, 2, 0}}};
  {
    ResultStore store(db);
    const StoredSweep sweep = store.add_sweep(make_sweep_record(spec));
    EXPECT_TRUE(store.write_run(sweep, run, result));
  }
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM timeseries WHERE run_id = 6"), 4);
  EXPECT_EQ(query_text(db, "SELECT time_s FROM timeseries WHERE time_s > 10"), "12.5");
  EXPECT_EQ(query_int(db, "SELECT collected FROM timeseries WHERE time_s = 5"), 1);
  EXPECT_EQ(query_int(db, "SELECT robots_searching FROM timeseries WHERE time_s = 5"), 2);
  EXPECT_EQ(query_int(db, "SELECT robots_returning FROM timeseries WHERE time_s = 12.5"), 2);
  // States of other algorithms are NULL, not 0.
  EXPECT_EQ(query_text(db, "SELECT robots_spiralling FROM timeseries WHERE time_s = 5"), "NULL");
  EXPECT_EQ(query_text(db, "SELECT robots_to_cell FROM timeseries WHERE time_s = 5"), "NULL");
}

TEST(StoreRoundTrip, AVersionOneStoreIsUpgradedWithATimeSeriesTable) {
  ScratchDir dir;
  const std::string db = dir.file("v1.sqlite");
  { ResultStore store(db); }
  {
    SqliteDb raw(db, SqliteDb::Mode::kReadWriteCreate);
    raw.exec("DROP TABLE timeseries; UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  }
  { ResultStore store(db); }
  EXPECT_EQ(query_text(db, "SELECT value FROM meta WHERE key = 'schema_version'"), "2");
  EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM sqlite_master WHERE name = 'timeseries'"), 1);
  {
    SqliteDb raw(db, SqliteDb::Mode::kReadWriteCreate);
    raw.exec("UPDATE meta SET value = '3' WHERE key = 'schema_version'");
  }
  EXPECT_THROW(ResultStore store(db), StoreError);  // a newer store is refused
}

/// Every table and column of docs/store-schema.md exists in a store, with the same type.
TEST(StoreRoundTrip, SchemaMatchesTheDocument) {
  const std::string doc = testing_support::read_text(SF_SOURCE_DIR "/docs/store-schema.md");
  const auto begin = doc.find("```sql\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = doc.find("```", begin + 7);
  ScratchDir dir;
  const std::string doc_db = dir.file("doc.sqlite");
  const std::string store_db = dir.file("store.sqlite");
  {
    SqliteDb db(doc_db, SqliteDb::Mode::kReadWriteCreate);
    db.exec(doc.substr(begin + 7, end - begin - 7));
  }
  { ResultStore store(store_db); }
  SqliteDb documented(doc_db, SqliteDb::Mode::kReadOnly);
  SqliteDb actual(store_db, SqliteDb::Mode::kReadOnly);
  SqliteStatement tables(documented, "SELECT name FROM sqlite_master WHERE type = 'table'");
  int table_count = 0;
  while (tables.step()) {
    const std::string table = tables.column_text(0);
    ++table_count;
    std::set<std::pair<std::string, std::string>> ours;
    SqliteStatement our_columns(actual, "PRAGMA table_info(" + sql_identifier(table) + ")");
    while (our_columns.step()) ours.emplace(our_columns.column_text(1), our_columns.column_text(2));
    SqliteStatement doc_columns(documented, "PRAGMA table_info(" + sql_identifier(table) + ")");
    while (doc_columns.step()) {
      const std::pair column{doc_columns.column_text(1), doc_columns.column_text(2)};
      EXPECT_TRUE(ours.count(column)) << table << "." << column.first << " " << column.second;
    }
  }
  // meta, sweeps, runs, milestones, pickups, deliveries, claims, builds, run_builds, timeseries
  EXPECT_EQ(table_count, 10);
}

}  // namespace
}  // namespace sf
