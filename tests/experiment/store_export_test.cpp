#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/export_command.h"
#include "store/export.h"
#include "store/store.h"
#include "store_test_support.h"
#include "sweep/sweep.h"

namespace sf {
namespace {

using testing_support::read_text;
using testing_support::ScratchDir;
namespace fs = std::filesystem;

using Records = std::vector<std::vector<std::string>>;

/// Minimal RFC 4180 reader (quoted fields, doubled quotes, CRLF records) for checking.
Records parse_csv(const std::string& text) {
  Records records(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    std::string& field = records.back().back();
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      records.back().emplace_back();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      ++i;
      records.emplace_back(1);
    } else {
      field += c;
    }
  }
  if (records.back().size() == 1 && records.back()[0].empty()) records.pop_back();
  return records;
}

TEST(StoreExport, CsvFieldQuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\rhere"), "\"cr\rhere\"");
}

constexpr const char* kSweep = R"(# a "quoted" comment, with commas
[arena]
size_m = 5
[sweep]
replicates = 2
[sweep.axes]
"resources.count" = [4, 8]
)";

std::string make_store(const ScratchDir& dir) {
  const std::string db = dir.file("store.sqlite");
  const SweepSpec spec = parse_sweep_text(kSweep, "exp,odd.toml");
  ResultStore store(db);
  const StoredSweep sweep = store.add_sweep(make_sweep_record(spec));
  RunResult result;
  result.resources = 4;
  result.sim_time_s = 10.0;
  result.events = {{1.25, EventKind::kPickup, 0, 1, {}}, {2.5, EventKind::kDelivery, 0, 1, {}}};
  result.picked_up = result.collected = 1;
  result.pickup_milestones_s = compute_milestones(result.pickup_times_s(), 4);
  result.delivery_milestones_s = compute_milestones(result.delivery_times_s(), 4);
  result.last_pickup_s = 1.25;
  store.write_run(sweep, sweep_run(spec, 0), result);
  store.write_run(sweep, sweep_run(spec, 3), result, "failed, with \"detail\"");
  return db;
}

TEST(StoreExport, OneCsvPerTableRoundTrips) {
  ScratchDir dir;
  const std::string db = make_store(dir);
  const std::string out = dir.file("csv/nested");
  EXPECT_EQ(export_store_csv(db, out), 2);
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(out)) files.push_back(entry.path().filename());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"deliveries.csv", "milestones.csv", "pickups.csv",
                                             "runs.csv", "sweeps.csv", "timeseries.csv"}));

  const Records sweeps = parse_csv(read_text(out + "/sweeps.csv"));
  ASSERT_EQ(sweeps.size(), 2u);
  const auto column = [&](const Records& records, const std::string& name) {
    const auto& header = records[0];
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  EXPECT_EQ(sweeps[1][column(sweeps, "file_text")], kSweep);
  EXPECT_EQ(sweeps[1][column(sweeps, "file_path")], "exp,odd.toml");

  const Records runs = parse_csv(read_text(out + "/runs.csv"));
  ASSERT_EQ(runs.size(), 3u);
  for (const auto& record : runs) EXPECT_EQ(record.size(), runs[0].size());
  EXPECT_EQ(runs[1][column(runs, "run_index")], "0");
  EXPECT_EQ(runs[2][column(runs, "run_index")], "3");
  EXPECT_EQ(runs[1][column(runs, "completion_s")], "");  // NULL
  EXPECT_EQ(runs[1][column(runs, "last_pickup_s")], "1.25");
  EXPECT_EQ(runs[1][column(runs, "resources.count")], "4");
  EXPECT_EQ(runs[2][column(runs, "resources.count")], "8");
  EXPECT_EQ(runs[2][column(runs, "extras")], R"({"error": "failed, with \"detail\""})");
  EXPECT_EQ(runs[1][column(runs, "arena.size_m")], "5.0");

  EXPECT_EQ(parse_csv(read_text(out + "/milestones.csv")).size(), 1u + 20u);  // not the failed run
  const Records pickups = parse_csv(read_text(out + "/pickups.csv"));
  ASSERT_EQ(pickups.size(), 2u);  // the failed run stores no events
  EXPECT_EQ(pickups[0], (std::vector<std::string>{"run_id", "idx", "time_s"}));
  EXPECT_EQ(pickups[1], (std::vector<std::string>{"1", "0", "1.25"}));
  EXPECT_NE(read_text(out + "/deliveries.csv").find("\r\n"), std::string::npos);
  const Records series = parse_csv(read_text(out + "/timeseries.csv"));
  ASSERT_EQ(series.size(), 1u);  // no run was sampled: the header only
  EXPECT_EQ(series[0][1], "time_s");
}

TEST(StoreExport, AVersionOneStoreHasNoTimeSeriesFile) {
  ScratchDir dir;
  const std::string db = make_store(dir);
  {
    SqliteDb raw(db, SqliteDb::Mode::kReadWriteCreate);
    raw.exec("DROP TABLE timeseries; UPDATE meta SET value = '1' WHERE key = 'schema_version'");
  }
  const std::string out = dir.file("csv");
  EXPECT_EQ(export_store_csv(db, out), 2);
  EXPECT_TRUE(fs::exists(out + "/runs.csv"));
  EXPECT_FALSE(fs::exists(out + "/timeseries.csv"));
}

TEST(StoreExport, BadInputWritesNothing) {
  ScratchDir dir;
  const std::string out = dir.file("csv");
  EXPECT_EQ(run_export_command({dir.file("missing.sqlite"), out}), 2);
  EXPECT_FALSE(fs::exists(out));
  testing_support::write_text(dir.file("text.sqlite"), "not a database\n");
  EXPECT_EQ(run_export_command({dir.file("text.sqlite"), out}), 2);
  EXPECT_FALSE(fs::exists(out));
  {
    SqliteDb db(dir.file("other.sqlite"), SqliteDb::Mode::kReadWriteCreate);
    db.exec("CREATE TABLE runs (x INTEGER)");
  }
  EXPECT_EQ(run_export_command({dir.file("other.sqlite"), out}), 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string db = make_store(dir);
  EXPECT_EQ(run_export_command({db, ""}), 2);
  EXPECT_EQ(run_export_command({db, out}), 0);
  EXPECT_TRUE(fs::exists(out + "/runs.csv"));
}

TEST(StoreExport, DumpOmitsColumns) {
  ScratchDir dir;
  const std::string db = make_store(dir);
  const std::string full = dump_store(db, {});
  const std::string without = dump_store(db, {"wall_s"});
  EXPECT_NE(full.find("wall_s"), std::string::npos);
  EXPECT_EQ(without.find("wall_s"), std::string::npos);
  EXPECT_NE(without.find("== deliveries"), std::string::npos);
}

}  // namespace
}  // namespace sf
