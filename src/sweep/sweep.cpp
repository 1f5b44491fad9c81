// The run matrix of a sweep: cells, run seeds, the sweep hash.
#include "sweep/sweep.h"

#include <fmt/format.h>

#include <algorithm>

#include "config/config_limits.h"
#include "config/result_json.h"
#include "core/hash.h"
#include "core/rng.h"

namespace sf {

namespace {

/// The axes of a cell list after the first advance with it: they are not a dimension.
bool follows_first_of_group(const SweepSpec& spec, std::size_t a) {
  return a > 0 && spec.axes[a].group >= 0 && spec.axes[a - 1].group == spec.axes[a].group;
}

}  // namespace

std::int64_t SweepSpec::cell_count() const {
  std::int64_t cells = 1;
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (!follows_first_of_group(*this, a))
      cells *= static_cast<std::int64_t>(axes[a].values.size());
  return cells;
}

std::vector<std::size_t> cell_value_indices(const SweepSpec& spec, std::int64_t cell_index) {
  std::vector<std::size_t> indices(spec.axes.size());
  auto rest = static_cast<std::size_t>(cell_index);
  for (std::size_t a = spec.axes.size(); a-- > 0;) {  // last axis varies fastest
    if (follows_first_of_group(spec, a)) continue;
    const std::size_t size = spec.axes[a].values.size();
    indices[a] = rest % size;
    rest /= size;
  }
  for (std::size_t a = 1; a < spec.axes.size(); ++a)
    if (follows_first_of_group(spec, a)) indices[a] = indices[a - 1];
  return indices;
}

std::string describe_cell(const SweepSpec& spec, std::int64_t cell_index) {
  const auto indices = cell_value_indices(spec, cell_index);
  std::string text;
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    text += fmt::format("{}{}={}", a ? ", " : "", spec.axes[a].key, spec.axes[a].texts[indices[a]]);
  return text;
}

SimConfig cell_config(const SweepSpec& spec, std::int64_t cell_index) {
  SimConfig config = spec.base;
  const auto indices = cell_value_indices(spec, cell_index);
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    set_config_value(config, spec.axes[a].key, spec.axes[a].values[indices[a]],
                     spec.axes[a].origin);
  return config;
}

namespace {

/// What value v of axis a contributes to run seeds: its canonical text, or for a path axis the
/// SHA-256 of the file's content (the derived key beside it), so that the seeds do not depend
/// on where the files sit (paths are stored resolved).
std::string seed_text(const SweepSpec& spec, std::size_t a, std::size_t v) {
  const SweepAxis& axis = spec.axes[a];
  if (axis.kind != FieldKind::kText) return axis.texts[v];
  SimConfig config = spec.base;
  set_config_value(config, axis.key, axis.values[v], axis.origin);
  const auto digest = config_entry(config, axis.key + "_sha256");
  return digest ? "sha256:" + digest->text : axis.texts[v];
}

}  // namespace

std::int64_t run_seed(const SweepSpec& spec, std::int64_t cell_index, std::int64_t replicate) {
  const auto indices = cell_value_indices(spec, cell_index);
  std::uint64_t layout = fnv1a64("swarmforage-run-seed-v1\n");
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    if (spec.axes[a].enters_seed)
      layout = fnv1a64(spec.axes[a].key + "=" + seed_text(spec, a, indices[a]) + "\n", layout);
  const std::uint64_t seed = mix_seed(static_cast<std::uint64_t>(spec.seed), layout,
                                      static_cast<std::uint64_t>(replicate));
  return static_cast<std::int64_t>(seed & 0x7fff'ffff'ffff'ffffULL);  // run.seed is >= 0
}

SweepRun sweep_run(const SweepSpec& spec, std::int64_t run_index) {
  SweepRun run;
  run.run_index = run_index;
  run.cell_index = run_index / spec.replicates;
  run.replicate = run_index % spec.replicates;
  run.config = cell_config(spec, run.cell_index);
  run.config.run.seed = run_seed(spec, run.cell_index, run.replicate);
  return run;
}

void validate_sweep_cells(const SweepSpec& spec) {
  double sweep_robot_ticks = 0.0;
  for (std::int64_t cell = 0; cell < spec.cell_count(); ++cell) {
    const std::string file = quote_input(spec.file_path);
    const std::string origin =
        spec.axes.empty()
            ? file
            : fmt::format("{}: cell {} ({})", file, cell, quote_input(describe_cell(spec, cell)));
    const SimConfig config = sweep_run(spec, cell * spec.replicates).config;
    validate_config(config, origin);
    sweep_robot_ticks += estimated_run_work(config) * static_cast<double>(spec.replicates);
  }
  if (sweep_robot_ticks > kMaxRobotTicksPerSweep)
    throw ConfigError(fmt::format(
        "{}: the sweep's {} runs need {:.3g} robot-ticks (robots x ticks at run.max_time_s), "
        "more than the {:.3g} limit; lower the replicates, the axes or the run sizes",
        quote_input(spec.file_path), spec.run_count(), sweep_robot_ticks, kMaxRobotTicksPerSweep));
}

std::string sweep_hash(const SweepSpec& spec) {
  std::uint64_t hash = fnv1a64("swarmforage-sweep-v1\n");
  hash = fnv1a64(hex64(config_hash(spec.base)) + "\n", hash);
  for (const auto& axis : spec.axes) {
    // A key of the cell list is marked (a sweep without one hashes as before).
    if (axis.group >= 0) hash = fnv1a64("cells:", hash);
    hash = fnv1a64(axis.key + "=", hash);
    for (std::size_t v = 0; v < axis.texts.size(); ++v) {
      hash = fnv1a64(axis.texts[v] + ",", hash);
      // A path axis: the content of each file too (its digest is in the config hash), so an
      // MPI rank that reads a different file refuses the sweep.
      if (axis.kind == FieldKind::kText) {
        SimConfig config = spec.base;
        set_config_value(config, axis.key, axis.values[v], axis.origin);
        hash = fnv1a64(hex64(config_hash(config)) + ",", hash);
      }
    }
    hash = fnv1a64("\n", hash);
  }
  hash = fnv1a64(fmt::format("replicates={}\nseed={}\n", spec.replicates, spec.seed), hash);
  return hex64(hash);
}

std::string axes_json(const SweepSpec& spec) {
  std::string out = "{";
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    const auto& axis = spec.axes[a];
    out += fmt::format("{}{}: [", a ? ", " : "", json_string(axis.key));
    // The values a key takes, each once (a key of the cell list may repeat values).
    std::vector<std::string> listed;
    for (const std::string& text : axis.texts)
      if (std::find(listed.begin(), listed.end(), text) == listed.end()) listed.push_back(text);
    for (std::size_t v = 0; v < listed.size(); ++v) {
      const bool quote = axis.kind == FieldKind::kChoice || axis.kind == FieldKind::kText;
      out += fmt::format("{}{}", v ? ", " : "", quote ? json_string(listed[v]) : listed[v]);
    }
    out += "]";
  }
  return out + "}";
}

}  // namespace sf
