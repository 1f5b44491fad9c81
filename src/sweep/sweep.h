#pragma once
// Sweep files: a base configuration (the sections of an experiment file) plus a [sweep]
// table with the sweep seed, the replicate count, [sweep.axes] (config key -> list of
// values) and optionally an explicit cell list ([sweep] cells). The run matrix is the cross
// product of the cell list (outermost) and the axes (first axis in the file next) times the
// replicates; run_index is cell-major, replicate-minor.
// Syntax: docs/sweeps.md.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.h"
#include "sim/sim_config.h"
#include "sim/timeseries.h"

namespace sf {

/// One axis: a configuration key and the values it takes, in file order.
struct SweepAxis {
  std::string key;
  FieldKind kind = FieldKind::kReal;
  std::vector<ConfigValue> values;
  std::vector<std::string> texts;  ///< canonical text of each value (as in the store columns)
  std::string origin;              ///< "file:line" of the axis
  /// False for keys that select the algorithm (swarm.algorithm, arpc.variant): they do not
  /// enter the run seed, so every algorithm of a cell and replicate sees the same layout.
  bool enters_seed = true;
  /// 0: a key of [sweep] cells, whose axes advance together (value k of each is cell k of the
  /// list) and come first; -1: an axis of [sweep.axes], crossed with the others.
  int group = -1;
};

struct SweepSpec {
  std::string name;       ///< [sweep] name, else the file stem
  std::string file_path;  ///< as given
  std::string file_text;  ///< verbatim
  SimConfig base;         ///< defaults + file sections + --set overrides
  std::int64_t seed = 1;  ///< sweep seed, root of every run seed (>= 0)
  std::int64_t replicates = 1;
  std::vector<SweepAxis> axes;
  /// [sweep] timeseries_every_s: each run's time series interval (0 = none stored). An output
  /// setting, not part of the sweep hash.
  double timeseries_every_s = kDefaultTimeSeriesEvery_s;

  std::int64_t cell_count() const;
  std::int64_t run_count() const { return cell_count() * replicates; }
};

/// Command-line changes applied while loading (they take part in the sweep hash).
struct SweepOverrides {
  std::vector<std::string> sets;           ///< "key=value", applied to the base config
  std::optional<std::int64_t> replicates;  ///< replaces [sweep] replicates
};

/// Upper bound on the size of a run matrix, to catch a mistyped axis early.
inline constexpr std::int64_t kMaxSweepRuns = 10'000'000;

/// Parses a sweep file's text. Throws ConfigError ("file:line: ...") on any problem.
SweepSpec parse_sweep_text(std::string_view text, std::string_view file_path,
                           const SweepOverrides& overrides = {});
/// Reads and parses a sweep file.
SweepSpec load_sweep_file(const std::string& path, const SweepOverrides& overrides = {});

/// One entry of the run matrix with its fully resolved configuration (run.seed set).
struct SweepRun {
  std::int64_t run_index = 0;
  std::int64_t cell_index = 0;
  std::int64_t replicate = 0;
  SimConfig config;
};

/// Value index of every axis for a cell (first axis outermost).
std::vector<std::size_t> cell_value_indices(const SweepSpec& spec, std::int64_t cell_index);
/// "swarm.algorithm=cpfa, resources.count=16" (empty for a sweep without axes).
std::string describe_cell(const SweepSpec& spec, std::int64_t cell_index);
/// Base config with the cell's axis values applied (run.seed not yet derived).
SimConfig cell_config(const SweepSpec& spec, std::int64_t cell_index);
/// Run seed = mix(sweep seed, the cell's values of the seed-entering axes, replicate),
/// in [0, 2^63).
std::int64_t run_seed(const SweepSpec& spec, std::int64_t cell_index, std::int64_t replicate);
SweepRun sweep_run(const SweepSpec& spec, std::int64_t run_index);

/// validate_config on every cell; throws ConfigError naming the file and the cell.
void validate_sweep_cells(const SweepSpec& spec);

/// 16 hex digits over the resolved sweep: base config, axes, replicates and seed.
std::string sweep_hash(const SweepSpec& spec);
/// {"key": [values...], ...} in file order, values typed as in the config.
std::string axes_json(const SweepSpec& spec);

}  // namespace sf
