#include "store/store.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "config/file_io.h"
#include "config/result_json.h"
#include "core/hash.h"
#include "sim/timeseries.h"
#include "store/store_builds.h"
#include "store/store_claims.h"
#include "store/store_extend.h"
#include "store/store_schema.h"

namespace sf {

namespace {

void bind_entry(SqliteStatement& statement, int index, const ConfigEntry& entry) {
  switch (entry.kind) {
    case FieldKind::kReal:
      statement.bind(index, entry.number);
      break;
    case FieldKind::kInteger:
      statement.bind(index, std::int64_t{std::stoll(entry.text)});
      break;
    case FieldKind::kBoolean:
      statement.bind(index, std::int64_t{entry.number != 0.0});
      break;
    case FieldKind::kChoice:
    case FieldKind::kText:
      statement.bind(index, std::string_view(entry.text));
      break;
  }
}

std::vector<StoredSweep> stored_sweeps(SqliteDb& db) {
  SqliteStatement query(db,
                        "SELECT sweep_id, name, sweep_hash, total_runs, first_run_id, replicates "
                        "FROM sweeps ORDER BY sweep_id");
  std::vector<StoredSweep> out;
  while (query.step())
    out.push_back({query.column_int64(0), query.column_text(1), query.column_text(2),
                   query.column_int64(3), query.column_int64(4), query.column_int64(5)});
  return out;
}

std::string run_extras(const RunResult& result, std::string_view error) {
  if (error.empty()) return extras_json(result.extras);
  return fmt::format("{{\"error\": {}}}", json_string(error));
}

}  // namespace

struct ResultStore::Impl {
  explicit Impl(const std::string& path) : db(path, SqliteDb::Mode::kReadWriteCreate) {
    check_existing_store(db);  // before WAL: never convert someone else's database
    open_pragmas(db);
    ensure_schema(db, config_entries(SimConfig{}));
  }
  SqliteDb db;
  std::optional<SqliteStatement> status, insert_run, insert_milestone, insert_pickup,
      insert_delivery, insert_timeseries, drop_claim, mark_build;
  std::int64_t build_id = 0;  ///< use_build(): every run written is marked with it
  double last_heartbeat_s = claim_clock_s();

  void prepare() {
    if (status) return;
    status.emplace(db, "SELECT status FROM runs WHERE run_id = ?");
    insert_run.emplace(db, insert_run_sql(config_entries(SimConfig{})));
    insert_milestone.emplace(db, "INSERT INTO milestones VALUES (?, ?, ?, ?)");
    insert_pickup.emplace(db, "INSERT INTO pickups VALUES (?, ?, ?)");
    insert_delivery.emplace(db, "INSERT INTO deliveries VALUES (?, ?, ?)");
    insert_timeseries.emplace(db, insert_timeseries_sql());
    drop_claim.emplace(db, "DELETE FROM claims WHERE sweep_id = ? AND run_index = ?");
    mark_build.emplace(db, "INSERT INTO run_builds VALUES (?, ?)");
  }
  std::optional<std::string> status_of(std::int64_t run_id);
  void delete_run(std::int64_t run_id);
  void write_row(std::int64_t run_id, std::int64_t sweep_id, const SweepRun& run,
                 const RunResult& result, std::string_view error);
  void write_milestones(std::int64_t run_id, std::string_view kind, const Milestones& times);
  void write_times(SqliteStatement& insert, std::int64_t run_id, const std::vector<double>& times);
  void write_timeseries(std::int64_t run_id, const TimeSeries& series);
};

std::optional<std::string> ResultStore::Impl::status_of(std::int64_t run_id) {
  status->bind(1, run_id);
  std::optional<std::string> text;
  if (status->step()) text = status->column_text(0);
  status->reset();
  return text;
}

void ResultStore::Impl::delete_run(std::int64_t run_id) {
  for (const auto* table :
       {"milestones", "pickups", "deliveries", "timeseries", "run_builds", "runs"})
    db.exec(fmt::format("DELETE FROM {} WHERE run_id = {}", table, run_id));
}

void ResultStore::Impl::write_row(std::int64_t run_id, std::int64_t sweep_id, const SweepRun& run,
                                  const RunResult& result, std::string_view error) {
  SqliteStatement& s = *insert_run;
  s.bind(1, run_id);
  s.bind(2, sweep_id);
  s.bind(3, run.run_index);
  s.bind(4, run.cell_index);
  s.bind(5, run.replicate);
  s.bind(6, run.config.run.seed);
  s.bind(7, std::string_view(hex64(config_hash(run.config))));
  s.bind(8, std::string_view(error.empty() ? "done" : "failed"));
  s.bind(9, result.sim_time_s);
  s.bind(10, result.collected);
  s.bind(11, result.picked_up);
  s.bind(12, result.last_pickup_s);
  s.bind(13, result.completion_s);
  s.bind(14, result.wall_s);
  s.bind(15, std::string_view(run_extras(result, error)));
  int index = kRunFixedColumns + 1;
  for (const auto& entry : config_entries(run.config)) bind_entry(s, index++, entry);
  s.run();
}

void ResultStore::Impl::write_milestones(std::int64_t run_id, std::string_view kind,
                                         const Milestones& times) {
  for (int k = 1; k <= kMilestoneCount; ++k) {
    insert_milestone->bind(1, run_id);
    insert_milestone->bind(2, kind);
    insert_milestone->bind(3, k / 10.0);
    insert_milestone->bind(4, times[k - 1]);
    insert_milestone->run();
  }
}

void ResultStore::Impl::write_times(SqliteStatement& insert, std::int64_t run_id,
                                    const std::vector<double>& times) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    insert.bind(1, run_id);
    insert.bind(2, static_cast<std::int64_t>(i));
    insert.bind(3, times[i]);
    insert.run();
  }
}

void ResultStore::Impl::write_timeseries(std::int64_t run_id, const TimeSeries& series) {
  if (series.samples.empty()) return;
  static const std::vector<std::string> columns = all_state_columns();
  std::vector<int> column_of;  // parameter index of each of the run's states
  for (const auto& state : series.state_names) {
    const auto at = std::find(columns.begin(), columns.end(), state);
    column_of.push_back(at == columns.end()
                            ? 0
                            : kTimeSeriesFixedColumns + 1 + static_cast<int>(at - columns.begin()));
  }
  SqliteStatement& s = *insert_timeseries;
  for (const auto& sample : series.samples) {
    s.bind(1, run_id);
    s.bind(2, sample.time_s);
    s.bind(3, sample.picked_up);
    s.bind(4, sample.collected);
    const std::int32_t counts[] = {sample.carrying, sample.pheromones, sample.clusters,
                                   sample.repulsive_points, sample.cells_visited};
    for (int i = 0; i < 5; ++i) s.bind(5 + i, std::int64_t{counts[i]});
    for (std::size_t c = 0; c < columns.size(); ++c)
      s.bind_null(kTimeSeriesFixedColumns + 1 + static_cast<int>(c));
    for (std::size_t k = 0; k < column_of.size() && k < sample.robots_in_state.size(); ++k)
      if (column_of[k] > 0) s.bind(column_of[k], std::int64_t{sample.robots_in_state[k]});
    s.run();
  }
}

NewStoreFiles::NewStoreFiles(const std::string& path) {
  // SQLite follows a symbolic link and puts its side files beside the target.
  const std::string target = resolved_path(path).string();
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    const std::string file = target + suffix;
    std::error_code error;
    const auto status = std::filesystem::symlink_status(file, error);
    if (status.type() == std::filesystem::file_type::not_found) missing_.push_back(file);
  }
}

void NewStoreFiles::remove_created() const {
  std::error_code ignored;
  for (const auto& file : missing_) std::filesystem::remove(file, ignored);
}

ResultStore::ResultStore(const std::string& path) {
  const NewStoreFiles new_files(path);
  try {
    impl_ = std::make_unique<Impl>(path);
  } catch (const StoreError&) {
    new_files.remove_created();  // a refused --db leaves the directory as it was
    throw;
  }
}
ResultStore::~ResultStore() = default;

const std::string& ResultStore::path() const { return impl_->db.path(); }

std::vector<StoredSweep> ResultStore::sweeps() { return stored_sweeps(impl_->db); }

StoredSweep ResultStore::add_sweep(const SweepRecord& r) {
  SqliteTransaction transaction(impl_->db);
  const StoredSweep added = insert_sweep(r);
  transaction.commit();
  return added;
}

StoredSweep ResultStore::insert_sweep(const SweepRecord& r) {
  SqliteStatement insert(impl_->db,
                         "INSERT INTO sweeps (name, file_path, file_text, sweep_hash, base_config, "
                         "axes, replicates, seed, total_runs, first_run_id) VALUES (?, ?, ?, ?, ?, "
                         "?, ?, ?, ?, (SELECT COALESCE(MAX(first_run_id + total_runs), 1) FROM "
                         "sweeps))");
  const std::string_view texts[] = {r.name,       r.file_path,   r.file_text,
                                    r.sweep_hash, r.base_config, r.axes};
  for (int i = 0; i < 6; ++i) insert.bind(i + 1, texts[i]);
  insert.bind(7, r.replicates);
  insert.bind(8, r.seed);
  insert.bind(9, r.total_runs);
  insert.run();
  const std::int64_t id = sqlite3_last_insert_rowid(impl_->db.handle());
  for (auto& sweep : sweeps())
    if (sweep.sweep_id == id) return sweep;
  throw StoreError(fmt::format("{}: the new sweep row vanished", quote_input(path())));
}

StoredSweep ResultStore::join_or_add_sweep(const SweepSpec& spec, bool force_new,
                                           std::int64_t* extended_from) {
  const SweepRecord record = make_sweep_record(spec);
  SqliteTransaction transaction(impl_->db);  // BEGIN IMMEDIATE: one writer looks and adds
  const auto stored = sweeps();
  std::vector<StoredSweep> same;
  for (const auto& sweep : stored)
    if (sweep.sweep_hash == record.sweep_hash) same.push_back(sweep);
  if (same.size() > 1)
    throw StoreError(fmt::format(
        "{}: damaged store: sweep '{}' (hash {}) is stored {} times (ids {} and {}; two sweeps "
        "started at once by an older swarmforage); keep one of them, or use another --db",
        quote_input(path()), quote_input(record.name), record.sweep_hash, same.size(),
        same[0].sweep_id, same[1].sweep_id));
  if (same.size() == 1) return same.front();
  const auto other_count = same_sweep_other_replicates(stored, spec);
  if (other_count && !force_new) {
    if (other_count->replicates > spec.replicates)
      throw ConfigError(other_sweep_message(path(), stored, record, other_count->replicates));
    const StoredSweep extended = extend_sweep(impl_->db, *other_count, record, spec.cell_count());
    transaction.commit();
    if (extended_from) *extended_from = other_count->replicates;
    return extended;
  }
  if (!stored.empty() && !force_new) throw ConfigError(other_sweep_message(path(), stored, record));
  const StoredSweep added = insert_sweep(record);
  transaction.commit();
  return added;
}

void ResultStore::check_sweep(const StoredSweep& sweep, const SweepSpec& spec) {
  SqliteDb& db = impl_->db;
  auto damaged = [&](const std::string& what) {
    return StoreError(fmt::format(
        "{}: damaged store: sweep '{}' (id {}): {}; repair the store or use another --db",
        quote_input(path()), quote_input(sweep.name), sweep.sweep_id, what));
  };
  // Every sweep row: typed columns and disjoint run-id ranges [first, first + total).
  SqliteStatement rows(db,
                       "SELECT sweep_id, typeof(total_runs), typeof(first_run_id), total_runs, "
                       "first_run_id FROM sweeps ORDER BY first_run_id, sweep_id");
  std::int64_t previous_end = 1, previous_id = 0;
  while (rows.step()) {
    const std::int64_t id = rows.column_int64(0);
    if (rows.column_text(1) != "integer" || rows.column_text(2) != "integer")
      throw damaged(
          fmt::format("sweep id {} has a total_runs or first_run_id that is not an "
                      "integer",
                      id));
    const std::int64_t total = rows.column_int64(3), first = rows.column_int64(4);
    if (total < 1 || total > kMaxSweepRuns || first < 1 || first > (std::int64_t{1} << 60))
      throw damaged(fmt::format("sweep id {} claims {} runs from run id {}", id, total, first));
    if (first < previous_end)
      throw damaged(fmt::format("the run ids of sweeps {} and {} overlap", previous_id, id));
    previous_end = first + total;
    previous_id = id;
  }
  if (sweep.total_runs != spec.run_count())
    throw damaged(fmt::format("total_runs is {}, the sweep file makes {} runs", sweep.total_runs,
                              spec.run_count()));
  // Every run row of the sweep: where it sits in the matrix, its status and seed.
  SqliteStatement runs(db,
                       "SELECT run_id, typeof(run_index), run_index, cell_index, replicate, seed, "
                       "status FROM runs WHERE sweep_id = ?");
  runs.bind(1, sweep.sweep_id);
  while (runs.step()) {
    const std::int64_t run_id = runs.column_int64(0), index = runs.column_int64(2);
    if (runs.column_text(1) != "integer" || index < 0 || index >= sweep.total_runs ||
        run_id != sweep.first_run_id + index)
      throw damaged(fmt::format("run id {} has run_index {} (expected run_id - first_run_id = {})",
                                run_id, quote_input(runs.column_text(2)),
                                run_id - sweep.first_run_id));
    const std::string status = runs.column_text(6);
    if (status != "done" && status != "failed")
      throw damaged(fmt::format("run {} has status '{}' (expected 'done' or 'failed')", index,
                                quote_input(status)));
    const std::int64_t cell = index / spec.replicates, replicate = index % spec.replicates;
    if (runs.column_int64(3) != cell || runs.column_int64(4) != replicate)
      throw damaged(fmt::format("run {} is stored as cell {}, replicate {} (expected {}, {})",
                                index, runs.column_int64(3), runs.column_int64(4), cell,
                                replicate));
    if (runs.column_int64(5) != run_seed(spec, cell, replicate))
      throw damaged(fmt::format("run {} has seed {}, the sweep derives {}", index,
                                runs.column_int64(5), run_seed(spec, cell, replicate)));
  }
  SqliteStatement strays(db,
                         "SELECT run_id, sweep_id FROM runs WHERE run_id >= ? AND run_id < ? AND "
                         "sweep_id != ? LIMIT 1");
  strays.bind(1, sweep.first_run_id);
  strays.bind(2, sweep.first_run_id + sweep.total_runs);
  strays.bind(3, sweep.sweep_id);
  if (strays.step())
    throw damaged(fmt::format("run id {} in its range belongs to sweep id {}",
                              strays.column_int64(0), strays.column_int64(1)));
}

std::vector<std::int64_t> ResultStore::claim_runs(const StoredSweep& sweep,
                                                  std::deque<std::int64_t>& candidates,
                                                  std::size_t want, bool skip_failed,
                                                  std::vector<std::int64_t>& busy,
                                                  std::string& busy_owner) {
  std::vector<std::int64_t> claimed;
  if (candidates.empty() || want == 0) return claimed;
  SqliteDb& db = impl_->db;
  SqliteTransaction transaction(db);
  require_same_layout(db, sweep, path());
  SqliteStatement status(db, "SELECT status FROM runs WHERE run_id = ?");
  SqliteStatement claim(db,
                        "SELECT owner, heartbeat_s FROM claims WHERE sweep_id = ? AND "
                        "run_index = ?");
  SqliteStatement insert(db, "INSERT OR REPLACE INTO claims VALUES (?, ?, ?, ?)");
  const double now = claim_clock_s();
  while (!candidates.empty() && claimed.size() < want) {
    const std::int64_t index = candidates.front();
    candidates.pop_front();
    status.bind(1, sweep.first_run_id + index);
    const std::string state = status.step() ? status.column_text(0) : "";
    status.reset();
    if (state == "done" || (skip_failed && state == "failed")) continue;
    claim.bind(1, sweep.sweep_id);
    claim.bind(2, index);
    if (claim.step()) {
      const std::string owner = claim.column_text(0);
      const bool taken =
          owner != claim_owner() && claim_owner_alive(owner, claim.column_double(1), now);
      claim.reset();
      if (taken) {
        busy.push_back(index);
        busy_owner = owner;
        continue;
      }
    } else {
      claim.reset();
    }
    insert.bind(1, sweep.sweep_id);
    insert.bind(2, index);
    insert.bind(3, std::string_view(claim_owner()));
    insert.bind(4, now);
    insert.run();
    claimed.push_back(index);
  }
  transaction.commit();
  return claimed;
}

void ResultStore::heartbeat_claims() {
  heartbeat_own_claims(impl_->db, "claims", impl_->last_heartbeat_s);
}

void ResultStore::release_claims() { release_own_claims(impl_->db, "claims"); }

std::int64_t ResultStore::done_count(std::int64_t sweep_id) {
  SqliteStatement query(impl_->db,
                        "SELECT COUNT(*) FROM runs WHERE sweep_id = ? AND status = 'done'");
  query.bind(1, sweep_id);
  query.step();
  return query.column_int64(0);
}

std::vector<std::int64_t> ResultStore::done_runs(std::int64_t sweep_id) {
  SqliteStatement query(impl_->db,
                        "SELECT run_index FROM runs WHERE sweep_id = ? AND status = 'done' "
                        "ORDER BY run_index");
  query.bind(1, sweep_id);
  std::vector<std::int64_t> out;
  while (query.step()) out.push_back(query.column_int64(0));
  return out;
}

bool ResultStore::write_run(const StoredSweep& sweep, const SweepRun& run, const RunResult& result,
                            std::string_view error) {
  impl_->prepare();
  const std::int64_t run_id = sweep.first_run_id + run.run_index;
  SqliteTransaction transaction(impl_->db);
  require_same_layout(impl_->db, sweep, path());
  impl_->drop_claim->bind(1, sweep.sweep_id);
  impl_->drop_claim->bind(2, run.run_index);
  impl_->drop_claim->run();
  const auto status = impl_->status_of(run_id);
  if (status == "done") {  // another process on this store stored it first
    transaction.commit();
    return false;
  }
  impl_->delete_run(run_id);  // a failed attempt, or rows a damaged store left behind
  impl_->write_row(run_id, sweep.sweep_id, run, result, error);
  if (impl_->build_id != 0) {
    impl_->mark_build->bind(1, run_id);
    impl_->mark_build->bind(2, impl_->build_id);
    impl_->mark_build->run();
  }
  if (!error.empty()) {  // a failed run has no events worth storing
    transaction.commit();
    return true;
  }
  impl_->write_milestones(run_id, "pickup", result.pickup_milestones_s);
  impl_->write_milestones(run_id, "delivery", result.delivery_milestones_s);
  impl_->write_times(*impl_->insert_pickup, run_id, result.pickup_times_s());
  impl_->write_times(*impl_->insert_delivery, run_id, result.delivery_times_s());
  impl_->write_timeseries(run_id, result.timeseries);
  transaction.commit();
  return true;
}

std::string ResultStore::use_build(const StoredSweep& sweep, bool allow_other_build) {
  const BuildUse use = sf::use_build(impl_->db, sweep.sweep_id, sweep.name, allow_other_build);
  impl_->build_id = use.build_id;
  return use.warning;
}

SweepRecord make_sweep_record(const SweepSpec& spec) {
  return {
      spec.name,       spec.file_path,  spec.file_text, sweep_hash(spec), config_to_toml(spec.base),
      axes_json(spec), spec.replicates, spec.seed,      spec.run_count()};
}

std::string other_sweep_message(const std::string& path, const std::vector<StoredSweep>& stored,
                                const SweepRecord& record, std::int64_t more_replicates) {
  if (more_replicates > 0)
    return fmt::format(
        "{}: holds sweep '{}' with {} replicates, more than the {} asked for; ask for {} or "
        "more (--replicates) to resume or extend it, or use another --db file",
        quote_input(path), quote_input(record.name), more_replicates, record.replicates,
        more_replicates);
  const auto& last = stored.back();
  const std::string others =
      stored.size() > 1 ? fmt::format(" and {} other sweep(s)", stored.size() - 1) : "";
  return fmt::format(
      "{}: holds sweep '{}' (hash {}){}, not this sweep '{}' (hash {}); use --force-new-sweep "
      "to add it to this store, or another --db file",
      quote_input(path), quote_input(last.name), quote_input(last.sweep_hash), others,
      quote_input(record.name), record.sweep_hash);
}

SweepPreview preview_sweep(const std::string& path, const SweepSpec& spec) {
  const std::string hash = sweep_hash(spec);
  SweepPreview preview;
  std::error_code error;
  if (!std::filesystem::exists(path, error) || std::filesystem::file_size(path, error) == 0 ||
      error)
    return preview;
  SqliteDb db(path, SqliteDb::Mode::kQueryOnly);
  check_existing_store(db);  // the refusals of a sweep, without creating the schema
  if (table_names(db).empty()) return preview;  // an empty database: the sweep would fill it
  preview.store_exists = true;
  preview.sweeps = stored_sweeps(db);
  const auto index_of = [&](std::int64_t sweep_id) {
    for (std::size_t i = 0; i < preview.sweeps.size(); ++i)
      if (preview.sweeps[i].sweep_id == sweep_id) return static_cast<std::int64_t>(i);
    return std::int64_t{-1};
  };
  for (const auto& sweep : preview.sweeps)
    if (sweep.sweep_hash == hash) {
      preview.same_index = index_of(sweep.sweep_id);
      break;
    }
  if (preview.same_index < 0) {
    const auto other = same_sweep_other_replicates(preview.sweeps, spec);
    if (!other) return preview;
    if (other->replicates > spec.replicates) {
      preview.more_replicates = other->replicates;
      return preview;
    }
    preview.same_index = index_of(other->sweep_id);
    preview.extends_from = other->replicates;
  }
  SqliteStatement done(db,
                       "SELECT cell_index, replicate, wall_s FROM runs WHERE sweep_id = ? AND "
                       "status = 'done' ORDER BY run_index");
  done.bind(1, preview.sweeps[static_cast<std::size_t>(preview.same_index)].sweep_id);
  while (done.step()) {
    // In the spec's layout: the same as stored unless the sweep is extended.
    preview.done.push_back(done.column_int64(0) * spec.replicates + done.column_int64(1));
    preview.done_wall_s += done.column_double(2);
  }
  return preview;
}

bool has_sqlite_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[16] = {};
  return in.read(header, sizeof header) &&
         std::string_view(header, 16) == std::string_view("SQLite format 3\0", 16);
}

void refuse_non_sqlite_store(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error) &&
      std::filesystem::file_size(path, error) > 0 && !error && !has_sqlite_header(path))
    throw ConfigError(
        fmt::format("{}: not an SQLite database; refusing to write into it (choose another --db)",
                    quote_input(path)));
}

}  // namespace sf
