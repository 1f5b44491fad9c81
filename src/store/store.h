#pragma once
// The result store: one SQLite file (WAL mode) holding sweeps and their runs, laid out as
// in docs/store-schema.md. One writer; every finished run is one transaction (its runs,
// milestones, pickups and deliveries rows), so a crash never leaves half a run.
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/run_result.h"
#include "store/store_sqlite.h"
#include "sweep/sweep.h"

namespace sf {

/// Version 2 added the timeseries table; a version-1 store is upgraded when a sweep opens it.
inline constexpr int kStoreSchemaVersion = 2;

/// The tables of a store in export order, each with the ORDER BY that lists it by key.
/// `optional`: absent from stores no sweep has opened since version 1 (export skips it).
struct StoreTable {
  std::string_view name;
  std::string_view order_by;
  bool optional = false;
};
inline constexpr StoreTable kStoreTables[] = {{"sweeps", "sweep_id"},
                                              {"runs", "run_id"},
                                              {"milestones", "run_id, kind, fraction"},
                                              {"pickups", "run_id, idx"},
                                              {"deliveries", "run_id, idx"},
                                              {"timeseries", "run_id, time_s", true}};

/// Measured size of one timeseries row in a store (SQLite pages, key included), in bytes:
/// a paper run (16 robots, about 3000 s, a sample every 10 s) adds about 300 rows.
inline constexpr double kTimeSeriesRowBytes = 40.0;

/// What a sweeps row holds (see docs/store-schema.md).
struct SweepRecord {
  std::string name;
  std::string file_path;
  std::string file_text;
  std::string sweep_hash;
  std::string base_config;  ///< TOML
  std::string axes;         ///< JSON
  std::int64_t replicates = 0;
  std::int64_t seed = 0;
  std::int64_t total_runs = 0;
};
SweepRecord make_sweep_record(const SweepSpec& spec);

/// A sweep already in the store. Its runs have run_id = first_run_id + run_index, so ids
/// do not depend on completion order, thread count or interruptions.
struct StoredSweep {
  std::int64_t sweep_id = 0;
  std::string name;
  std::string sweep_hash;
  std::int64_t total_runs = 0;
  std::int64_t first_run_id = 1;
  std::int64_t replicates = 0;
};

class ResultStore {
 public:
  /// Opens or creates the store; creates the schema in an empty file, adds columns for
  /// configuration keys the file does not have yet. Throws StoreError (not SQLite, not a
  /// swarmforage store, other schema version, cannot open).
  explicit ResultStore(const std::string& path);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  const std::string& path() const;
  std::vector<StoredSweep> sweeps();
  StoredSweep add_sweep(const SweepRecord& record);
  /// The stored sweep with the spec's hash, else the stored sweep that is the spec with fewer
  /// replicates, extended to the spec's count (store_extend.h; `extended_from` = its former
  /// count), else a new one (in an empty store, or with `force_new`): looked up and added in
  /// one write transaction, so that two processes starting the same sweep on one store get one
  /// sweep row and both join it. Throws ConfigError if the store holds another sweep (or this
  /// one with more replicates) and not `force_new`.
  StoredSweep join_or_add_sweep(const SweepSpec& spec, bool force_new,
                                std::int64_t* extended_from = nullptr);
  /// Checks what the store holds for `sweep` against the spec it is resumed with (run count,
  /// run ids, indices, seeds, statuses, run-id ranges of the other sweeps); throws StoreError
  /// "PATH: damaged store: ..." naming the first problem.
  void check_sweep(const StoredSweep& sweep, const SweepSpec& spec);
  /// Marks every run written from now on with this binary's build (store_builds.h); returns
  /// a warning line if runs of the sweep come from another build. Throws ConfigError then,
  /// unless `allow_other_build`.
  std::string use_build(const StoredSweep& sweep, bool allow_other_build);
  /// run_index of every run of the sweep with status 'done', ascending.
  std::vector<std::int64_t> done_runs(std::int64_t sweep_id);
  /// Writes one run in one transaction, replacing an earlier failed attempt, and drops its
  /// claim. `error` non-empty marks the run 'failed' (the message goes to extras.error; no
  /// milestones, pickups or deliveries rows). Returns false (and writes nothing) if the run
  /// is already 'done'.
  bool write_run(const StoredSweep& sweep, const SweepRun& run, const RunResult& result,
                 std::string_view error = {});

  /// Claims (in one transaction) up to `want` runs of `candidates`, taken from the front:
  /// runs already done (or, with `skip_failed`, failed) are dropped, runs claimed by another
  /// live process are appended to `busy` (their owner to `busy_owner`); the others are
  /// claimed for this process and returned. See store_claims.h.
  std::vector<std::int64_t> claim_runs(const StoredSweep& sweep,
                                       std::deque<std::int64_t>& candidates, std::size_t want,
                                       bool skip_failed, std::vector<std::int64_t>& busy,
                                       std::string& busy_owner);
  /// Refreshes the heartbeat of this process's claims (at most every kClaimHeartbeat_s).
  void heartbeat_claims();
  /// Drops every claim of this process (runs not finished are free again).
  void release_claims();
  /// Runs of the sweep with status 'done'.
  std::int64_t done_count(std::int64_t sweep_id);

 private:
  StoredSweep insert_sweep(const SweepRecord& record);  ///< inside a transaction
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a store holds for one sweep, read without writing anything (`sweep --dry-run`).
struct SweepPreview {
  bool store_exists = false;         ///< false: no file yet (or an empty one)
  std::vector<StoredSweep> sweeps;   ///< every sweep of the store, by sweep_id
  std::int64_t same_index = -1;      ///< index in `sweeps` of the sweep asked for (or extended)
  std::int64_t extends_from = 0;     ///< > 0: that sweep has this many replicates, fewer
  std::int64_t more_replicates = 0;  ///< > 0: the store has the sweep with this many, more
  /// run_index (in the spec's layout) of that sweep's runs with status 'done'.
  std::vector<std::int64_t> done;
  double done_wall_s = 0.0;  ///< their summed wall_s
};
/// Reads `path` (query-only) for the sweep of `spec` (or that sweep with fewer replicates).
/// Throws StoreError for a file that is not a result store (not SQLite, an evolve store, ...).
SweepPreview preview_sweep(const std::string& path, const SweepSpec& spec);

/// The refusal of a sweep against a store that holds others (`stored` not empty), as
/// join_or_add_sweep throws it without `force_new`; `more_replicates` > 0: the store holds
/// this sweep with that many replicates, more than asked for.
std::string other_sweep_message(const std::string& path, const std::vector<StoredSweep>& stored,
                                const SweepRecord& record, std::int64_t more_replicates = 0);

/// The files of a store (the file, -wal, -shm, -journal) that do not exist yet, so that a
/// store that fails to open can delete those SQLite created meanwhile (call only once the
/// connection is closed). Symbolic links are followed as SQLite follows them: a dangling
/// link is not "missing" (the link itself is never removed), its target is.
class NewStoreFiles {
 public:
  explicit NewStoreFiles(const std::string& path);
  void remove_created() const;

 private:
  std::vector<std::string> missing_;
};

/// True if the file starts with the SQLite header ("SQLite format 3\0"); false for a
/// missing, empty or other file.
bool has_sqlite_header(const std::string& path);
/// Refuses (ConfigError, naming the file) a --db file that has bytes but is not an SQLite
/// database, before anything is written into it.
void refuse_non_sqlite_store(const std::string& path);

}  // namespace sf
