// Parsing of sweep files (TOML): the base sections go through set_config_value, the
// [sweep] table is read here. Every error is one line starting with "file:line".
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "config/file_io.h"
#include "sim/algorithms.h"
#include "sweep/sweep.h"

namespace sf {

namespace {

constexpr std::int64_t kMaxReplicates = 1'000'000;
constexpr double kMaxTimeSeriesEvery_s = 1.0e7;
/// Axes that pick the algorithm rather than the environment; they do not enter run seeds.

std::string origin_of(std::string_view file, const toml::node& node) {
  const auto& where = node.source().begin;
  return where.line ? fmt::format("{}:{}", quote_input(file), where.line) : quote_input(file);
}

/// A scalar TOML value as a ConfigValue; lists and tables are errors.
ConfigValue scalar_value(const toml::node& node, std::string_view origin, std::string_view key,
                         std::string_view list_hint) {
  if (auto v = node.as_boolean()) return v->get();
  if (auto v = node.as_integer()) return v->get();
  if (auto v = node.as_floating_point()) return v->get();
  if (auto v = node.as_string()) return v->get();
  throw ConfigError(fmt::format("{}: key '{}': expected a single value, got a {}{}", origin, key,
                                node.is_array() ? "list" : "table", list_hint));
}

/// Throws the config layer's "unknown key (did you mean ...)" message if key is not a key.
void require_config_key(std::string_view key, std::string_view origin) {
  if (is_config_key(key)) return;
  SimConfig scratch;
  set_config_value(scratch, key, ConfigValue{false}, origin);  // throws: unknown key
}

void reject_run_seed(std::string_view key, std::string_view origin) {
  if (key == "run.seed")
    throw ConfigError(fmt::format(
        "{}: key 'run.seed': run seeds are derived from [sweep] seed; set that instead", origin));
}

void apply_base_section(SimConfig& base, std::string_view file, std::string_view section,
                        const toml::node& node) {
  const auto* table = node.as_table();
  if (!table)
    throw ConfigError(fmt::format("{}: '{}' must be a [section] table (or a key of [sweep])",
                                  origin_of(file, node), section));
  for (const auto& [name, value] : *table) {
    const std::string key = fmt::format("{}.{}", section, name.str());
    const std::string origin = origin_of(file, value);
    require_config_key(key, origin);
    reject_run_seed(key, origin);
    set_config_value(base, key,
                     scalar_value(value, origin, key, " (lists of values go in [sweep.axes])"),
                     origin, config_folder(file));
  }
}

/// An axis given as a range, "key" = { from = A, to = B, step = S }: the values A, A + S, ...
/// up to B inclusive (step default 1), for integer and real keys.
struct AxisRange {
  FieldKind kind = FieldKind::kInteger;
  double from = 0.0, step = 1.0;
  std::int64_t count = 0;
};

/// Upper bound on the values of one range (a list is bounded by the 1 MiB file size; the
/// cells the axes make are checked against kMaxSweepRuns as well).
constexpr std::int64_t kMaxRangeValues = 100'000;

AxisRange parse_range(std::string_view file, const std::string& key, const toml::table& table) {
  const std::string origin = origin_of(file, table);
  const FieldKind kind = config_entry(SimConfig{}, key)->kind;
  if (kind != FieldKind::kInteger && kind != FieldKind::kReal)
    throw ConfigError(fmt::format(
        "{}: axis '{}': a range {{ from, to, step }} needs a numeric key; list the values "
        "instead, e.g. [\"a\", \"b\"]",
        origin, key));
  const bool integer = kind == FieldKind::kInteger;
  const char* expected = integer ? "an integer" : "a number";
  std::optional<double> from, to, step;
  for (const auto& [name, node] : table) {
    const std::string field(name.str());
    const std::string where = origin_of(file, node);
    std::optional<double>* slot = field == "from"   ? &from
                                  : field == "to"   ? &to
                                  : field == "step" ? &step
                                                    : nullptr;
    if (!slot)
      throw ConfigError(fmt::format(
          "{}: axis '{}': unknown range key '{}' (expected from, to and optionally step)", where,
          key, quote_input(field)));
    if (const auto* i = node.as_integer())
      *slot = static_cast<double>(i->get());
    else if (const auto* f = node.as_floating_point(); f && !integer)
      *slot = f->get();
    else
      throw ConfigError(
          fmt::format("{}: axis '{}': range key '{}': expected {}", where, key, field, expected));
    if (!std::isfinite(**slot) || std::abs(**slot) > 9.0e15)
      throw ConfigError(fmt::format("{}: axis '{}': range key '{}': expected {} of at most 9e15",
                                    where, key, field, expected));
  }
  if (!from || !to)
    throw ConfigError(
        fmt::format("{}: axis '{}': a range needs 'from' and 'to' (and optionally "
                    "'step'), e.g. {{ from = 8, to = 16, step = 2 }}",
                    origin, key));
  AxisRange range{kind, *from, step.value_or(1.0), 0};
  if (!(range.step > 0.0))
    throw ConfigError(
        fmt::format("{}: axis '{}': range step {}: expected a step > 0", origin, key, range.step));
  if (*to < *from)
    throw ConfigError(fmt::format("{}: axis '{}': range from {} to {}: expected to >= from", origin,
                                  key, *from, *to));
  // A little slack, so that from = 0.1, to = 0.3, step = 0.1 includes 0.3.
  const double steps = std::floor((*to - *from) / range.step * (1.0 + 1e-12) + 1e-9);
  if (steps + 1.0 > static_cast<double>(kMaxRangeValues))
    throw ConfigError(
        fmt::format("{}: axis '{}': the range makes {:.0f} values, more than the "
                    "limit of {} per axis",
                    origin, key, steps + 1.0, kMaxRangeValues));
  range.count = static_cast<std::int64_t>(steps) + 1;
  return range;
}

/// A table in [sweep.axes] is a range if its key is a configuration key (else it holds keys).
bool is_range(const std::string& key, const toml::node& node) {
  return node.is_table() && is_config_key(key);
}

SweepAxis parse_axis(std::string_view file, const std::string& key, const toml::node& node) {
  SweepAxis axis;
  axis.key = key;
  axis.origin = origin_of(file, node);
  require_config_key(key, axis.origin);
  reject_run_seed(key, axis.origin);
  std::vector<std::pair<ConfigValue, std::string>> elements;  // value, where
  if (const auto* table = node.as_table()) {
    const AxisRange range = parse_range(file, key, *table);
    elements.reserve(static_cast<std::size_t>(range.count));
    for (std::int64_t i = 0; i < range.count; ++i) {
      // 12 significant digits: 0.1 + 2 x 0.1 is 0.3, as written in a list.
      const double value =
          std::stod(fmt::format("{:.12g}", range.from + static_cast<double>(i) * range.step));
      elements.emplace_back(range.kind == FieldKind::kInteger
                                ? ConfigValue{static_cast<std::int64_t>(std::llround(value))}
                                : ConfigValue{value},
                            axis.origin);
    }
  } else if (const auto* list = node.as_array()) {
    if (list->empty())
      throw ConfigError(
          fmt::format("{}: axis '{}': empty list (give at least one value)", axis.origin, key));
    elements.reserve(list->size());
    for (const auto& element : *list) {
      const std::string origin = origin_of(file, element);
      elements.emplace_back(scalar_value(element, origin, key, " inside an axis list"), origin);
    }
  } else {
    throw ConfigError(
        fmt::format("{}: axis '{}': expected a list of values, e.g. [1, 2], or a range, e.g. "
                    "{{ from = 8, to = 16, step = 2 }}",
                    axis.origin, key));
  }
  // Values are compared by value: the canonical text of each (the setter makes -0.0 0.0, and
  // 8 and 8.0 of a real key are the same real), in a hash set, so a long axis stays linear.
  SimConfig scratch;
  std::unordered_map<std::string, std::string> seen;  // canonical text -> where
  axis.values.reserve(elements.size());
  axis.texts.reserve(elements.size());
  for (const auto& [value, origin] : elements) {
    set_config_value(scratch, key, value, origin, config_folder(file));  // type, range, file
    const ConfigEntry entry = *config_entry(scratch, key);
    const auto [where, fresh] = seen.emplace(entry.text, origin);
    if (!fresh)
      throw ConfigError(fmt::format("{}: axis '{}': value {} appears twice (first at {})", origin,
                                    key, quote_input(entry.text), where->second));
    axis.kind = entry.kind;
    // A path is kept resolved (absolute), so cell_config need not know the sweep's folder.
    axis.values.push_back(entry.kind == FieldKind::kText ? ConfigValue{entry.text} : value);
    axis.texts.push_back(entry.text);
  }
  const std::vector<std::string>& selecting = algorithm_selecting_keys();
  axis.enters_seed = std::find(selecting.begin(), selecting.end(), key) == selecting.end();
  return axis;
}

/// Axes keyed either "section.name" = [...] or section.name = [...] (a nested table).
void collect_axes(std::string_view file, const toml::table& table, const std::string& prefix,
                  std::vector<std::pair<toml::source_position, SweepAxis>>& out) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const auto* nested = node.as_table(); nested && !is_range(key, node)) {
      collect_axes(file, *nested, key, out);
      continue;
    }
    out.emplace_back(node.source().begin, parse_axis(file, key, node));
  }
}

/// Where each axis key is given (a key spelled twice is refused before any value is read),
/// and the cell count the lists make, checked against the run limit before they are parsed.
struct AxisKeyCheck {
  std::unordered_map<std::string, const toml::node*> seen;
  double cells = 1.0;
};

void check_axis_keys(std::string_view file, const toml::table& table, const std::string& prefix,
                     AxisKeyCheck& check) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const auto* nested = node.as_table(); nested && !is_range(key, node)) {
      check_axis_keys(file, *nested, key, check);
      continue;
    }
    const auto [where, fresh] = check.seen.emplace(key, &node);
    if (!fresh) {
      // Name the later of the two lines (toml++ tables are sorted by key, not by line).
      const toml::node* first = where->second;
      const toml::node* second = &node;
      if (second->source().begin.line < first->source().begin.line) std::swap(first, second);
      throw ConfigError(fmt::format(
          "{}: axis '{}' is given twice (also at {}: a quoted \"{}\" and a dotted {} name the "
          "same key)",
          origin_of(file, *second), quote_input(key), origin_of(file, *first), quote_input(key),
          quote_input(key)));
    }
    if (const auto* list = node.as_array()) check.cells *= static_cast<double>(list->size());
    if (const auto* range = node.as_table()) {
      reject_run_seed(key, origin_of(file, node));
      check.cells *= static_cast<double>(parse_range(file, key, *range).count);
    }
  }
}

std::vector<SweepAxis> parse_axes(std::string_view file, const toml::node& node) {
  const auto* table = node.as_table();
  if (!table)
    throw ConfigError(
        fmt::format("{}: 'sweep.axes' must be a table of key = [values]", origin_of(file, node)));
  AxisKeyCheck check;
  check_axis_keys(file, *table, "", check);
  if (check.cells > static_cast<double>(kMaxSweepRuns))
    throw ConfigError(fmt::format("{}: the axes make {:.0f} cells, more runs than the limit of {}",
                                  quote_input(file), check.cells, kMaxSweepRuns));
  std::vector<std::pair<toml::source_position, SweepAxis>> found;
  collect_axes(file, *table, "", found);
  // toml++ tables are sorted by key; the file order decides which axis is outermost.
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return std::pair(a.first.line, a.first.column) < std::pair(b.first.line, b.first.column);
  });
  std::vector<SweepAxis> axes;
  for (auto& [where, axis] : found) axes.push_back(std::move(axis));
  return axes;
}

/// A cell's keys: "section.name" = v or section.name = v (nested tables), in key order.
void flatten_cell(const toml::table& table, const std::string& prefix,
                  std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const auto* nested = node.as_table(); nested && !is_config_key(key))
      flatten_cell(*nested, key, out);
    else
      out.emplace_back(key, &node);
  }
}

/// [sweep] cells = [{ "k1" = a, "k2" = b }, ...]: an explicit list of cells, each setting the
/// same keys. They become axes of one group (their values advance together, one per cell of
/// the list), crossed with [sweep.axes] as one more axis, outermost.
std::vector<SweepAxis> parse_cells(std::string_view file, const toml::node& node) {
  const std::string origin = origin_of(file, node);
  const auto* list = node.as_array();
  if (!list || list->empty())
    throw ConfigError(
        fmt::format("{}: key 'sweep.cells': expected a non-empty list of tables, e.g. [{{ "
                    "\"swarm.robots\" = 8, \"arena.size_m\" = 7.0 }}]",
                    origin));
  if (list->size() > static_cast<std::size_t>(kMaxSweepRuns))
    throw ConfigError(fmt::format("{}: key 'sweep.cells': {} cells, more runs than the limit of {}",
                                  origin, list->size(), kMaxSweepRuns));
  std::vector<SweepAxis> axes;
  std::unordered_map<std::string, std::string> seen;  // the cell's canonical texts -> where
  const std::vector<std::string>& selecting = algorithm_selecting_keys();
  for (const auto& element : *list) {
    const std::string where = origin_of(file, element);
    const auto* table = element.as_table();
    std::vector<std::pair<std::string, const toml::node*>> cell;
    if (table) flatten_cell(*table, "", cell);
    if (cell.empty())
      throw ConfigError(fmt::format(
          "{}: key 'sweep.cells': expected a table of key = value for each cell", where));
    const bool first_cell = axes.empty();
    if (!first_cell && cell.size() != axes.size())
      throw ConfigError(fmt::format(
          "{}: key 'sweep.cells': this cell sets {} keys, the first cell {}; every cell sets "
          "the same keys",
          where, cell.size(), axes.size()));
    SimConfig scratch;
    std::string texts;
    for (std::size_t column = 0; column < cell.size(); ++column) {
      const auto& [key, value] = cell[column];
      const std::string at = origin_of(file, *value);
      if (first_cell) {
        require_config_key(key, at);
        reject_run_seed(key, at);
        SweepAxis axis;
        axis.key = key;
        axis.origin = at;
        axis.group = 0;
        axis.enters_seed = std::find(selecting.begin(), selecting.end(), key) == selecting.end();
        axes.push_back(std::move(axis));
      } else if (axes[column].key != key) {
        throw ConfigError(fmt::format(
            "{}: key 'sweep.cells': key '{}' is not set by the first cell (at {}); every cell "
            "sets the same keys",
            at, quote_input(key), axes.front().origin));
      }
      const ConfigValue v = scalar_value(*value, at, key, " inside a cell");
      set_config_value(scratch, key, v, at);  // type and range check
      const ConfigEntry entry = *config_entry(scratch, key);
      axes[column].kind = entry.kind;
      axes[column].values.push_back(v);
      axes[column].texts.push_back(entry.text);
      texts += key + "=" + entry.text + "\n";
    }
    const auto [first, fresh] = seen.emplace(texts, where);
    if (!fresh)
      throw ConfigError(
          fmt::format("{}: key 'sweep.cells': the same cell as at {}", where, first->second));
  }
  return axes;
}

std::int64_t integer_in(const toml::node& node, std::string_view origin, std::string_view key,
                        std::int64_t min, std::int64_t max) {
  const auto* value = node.as_integer();
  if (!value || value->get() < min || value->get() > max)
    throw ConfigError(
        fmt::format("{}: key '{}': expected an integer in [{}, {}]", origin, key, min, max));
  return value->get();
}

/// Reads [sweep]; returns true if it set replicates.
bool apply_sweep_table(SweepSpec& spec, std::string_view file, const toml::node& node) {
  const auto* table = node.as_table();
  if (!table) throw ConfigError(fmt::format("{}: 'sweep' must be a table", origin_of(file, node)));
  bool have_replicates = false;
  std::vector<SweepAxis> crossed, listed;
  for (const auto& [name, value] : *table) {
    const std::string origin = origin_of(file, value);
    const std::string_view key = name.str();
    if (key == "name") {
      const auto* text = value.as_string();
      if (!text || text->get().empty())
        throw ConfigError(fmt::format("{}: key 'sweep.name': expected a non-empty string", origin));
      if (auto problem = name_problem(text->get()))
        throw ConfigError(fmt::format("{}: key 'sweep.name': {}", origin, *problem));
      spec.name = text->get();
    } else if (key == "seed") {
      spec.seed = integer_in(value, origin, "sweep.seed", 0, INT64_MAX);
    } else if (key == "replicates") {
      spec.replicates = integer_in(value, origin, "sweep.replicates", 1, kMaxReplicates);
      have_replicates = true;
    } else if (key == "axes") {
      crossed = parse_axes(file, value);
    } else if (key == "cells") {
      listed = parse_cells(file, value);
    } else if (key == "timeseries_every_s") {
      const auto number = value.value<double>();
      if (!number || !(*number >= 0.0 && *number <= kMaxTimeSeriesEvery_s))
        throw ConfigError(fmt::format(
            "{}: key 'sweep.timeseries_every_s': expected a number of seconds in [0, {:g}] "
            "(0: no time series)",
            origin, kMaxTimeSeriesEvery_s));
      spec.timeseries_every_s = *number;
    } else {
      throw ConfigError(
          fmt::format("{}: unknown key 'sweep.{}' (expected name, seed, replicates, "
                      "timeseries_every_s, axes or cells)",
                      origin, quote_input(key)));
    }
  }
  for (const SweepAxis& axis : listed)
    for (const SweepAxis& other : crossed)
      if (axis.key == other.key)
        throw ConfigError(fmt::format(
            "{}: key '{}' is set by both [sweep] cells and [sweep.axes] (also at {}); give it in "
            "one of them",
            other.origin, quote_input(axis.key), axis.origin));
  spec.axes = std::move(listed);  // the cell list is the outermost axis
  spec.axes.insert(spec.axes.end(), std::make_move_iterator(crossed.begin()),
                   std::make_move_iterator(crossed.end()));
  return have_replicates;
}

toml::table parse_toml(std::string_view text, std::string_view file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw ConfigError(fmt::format("{}:{}:{}: TOML syntax error: {}", quote_input(file), where.line,
                                  where.column, quote_input(e.description())));
  }
}

void apply_overrides(SweepSpec& spec, const SweepOverrides& overrides, bool have_replicates) {
  for (const auto& assignment : overrides.sets) {
    reject_run_seed(assignment.substr(0, assignment.find('=')), "--set " + assignment);
    apply_override(spec.base, assignment);
  }
  if (overrides.replicates) {
    if (*overrides.replicates < 1 || *overrides.replicates > kMaxReplicates)
      throw ConfigError(fmt::format("--replicates {}: expected an integer in [1, {}]",
                                    *overrides.replicates, kMaxReplicates));
    spec.replicates = *overrides.replicates;
  } else if (!have_replicates) {
    throw ConfigError(
        fmt::format("{}: [sweep] has no 'replicates' (runs per cell, e.g. replicates = 50)",
                    quote_input(spec.file_path)));
  }
}

void check_matrix_size(const SweepSpec& spec) {
  double runs = static_cast<double>(spec.replicates);
  for (const auto& axis : spec.axes)
    if (axis.group < 0 || &axis == &spec.axes.front())  // a cell list counts once
      runs *= static_cast<double>(axis.values.size());
  if (runs > static_cast<double>(kMaxSweepRuns))
    throw ConfigError(fmt::format("{}: the run matrix has {:.0f} runs (limit {})",
                                  quote_input(spec.file_path), runs, kMaxSweepRuns));
}

}  // namespace

SweepSpec parse_sweep_text(std::string_view text, std::string_view file_path,
                           const SweepOverrides& overrides) {
  SweepSpec spec;
  spec.file_path = std::string(file_path);
  spec.file_text = std::string(text);
  spec.name = default_name(spec.file_path);
  const toml::table root = parse_toml(text, file_path);
  const toml::node* sweep = root.get("sweep");
  if (!sweep)
    throw ConfigError(
        fmt::format("{}: no [sweep] table (a sweep file needs [sweep] replicates and [sweep.axes])",
                    quote_input(file_path)));
  bool have_replicates = apply_sweep_table(spec, file_path, *sweep);
  for (const auto& [section, node] : root)
    if (section.str() != "sweep") apply_base_section(spec.base, file_path, section.str(), node);
  apply_overrides(spec, overrides, have_replicates);
  spec.base.run.seed = spec.seed;  // informative only: every run's seed is derived
  check_matrix_size(spec);
  return spec;
}

SweepSpec load_sweep_file(const std::string& path, const SweepOverrides& overrides) {
  return parse_sweep_text(read_input_file(path, "sweep file"), path, overrides);
}

}  // namespace sf
