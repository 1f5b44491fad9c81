#include "fidelity/fidelity_reference.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "config/config.h"
#include "config/file_io.h"

namespace sf {

namespace {

namespace fs = std::filesystem;

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

/// The whole field (spaces aside) as a finite number, or nothing ("12abc" and "nan" are not).
std::optional<double> strict_number(std::string_view field) {
  const std::string_view text = trimmed(field);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const auto comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

/// The file's text (a regular file of at most kMaxInputFileBytes), as a stream.
std::istringstream open_measurements(const fs::path& path) {
  return std::istringstream(read_input_file(path.string(), "reference measurements"));
}

/// A CSV with a header row: every later row is numbers, one per header column.
struct NumericTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<int> line_numbers;

  std::optional<std::size_t> column(std::string_view name) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return c;
    return std::nullopt;
  }
  std::size_t required(std::string_view name, const std::string& file) const {
    if (auto c = column(name)) return *c;
    throw ConfigError(fmt::format("{}:1: missing column '{}'", file, name));
  }
};

NumericTable read_numeric_table(const fs::path& path) {
  std::istringstream in = open_measurements(path);
  const std::string file = quote_input(path.string());
  NumericTable table;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty() || line[0] == '#') continue;
    const auto fields = split_commas(line);
    if (table.columns.empty()) {
      for (const auto field : fields) table.columns.emplace_back(trimmed(field));
      continue;
    }
    if (fields.size() != table.columns.size())
      throw ConfigError(fmt::format("{}:{}: expected {} fields, got {}", file, line_number,
                                    table.columns.size(), fields.size()));
    std::vector<double> row;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const auto value = strict_number(fields[c]);
      if (!value)
        throw ConfigError(fmt::format("{}:{}: {} '{}' is not a number", file, line_number,
                                      table.columns[c], std::string(trimmed(fields[c]))));
      row.push_back(*value);
    }
    table.rows.push_back(std::move(row));
    table.line_numbers.push_back(line_number);
  }
  if (table.rows.empty()) throw ConfigError(fmt::format("{}: no measurements found", file));
  return table;
}

std::int64_t whole_number(double value, const std::string& file, int line, const char* what) {
  if (value != std::floor(value) || value < 0.0 || value > 1e15)
    throw ConfigError(
        fmt::format("{}:{}: {} '{}' is not a whole number >= 0", file, line, what, value));
  return static_cast<std::int64_t>(value);
}

std::vector<ReferenceRun> read_runs(const fs::path& path) {
  const NumericTable table = read_numeric_table(path);
  const std::string file = path.string();
  const std::size_t seed = table.required("seed", file);
  const std::size_t last = table.required("last_pickup_s", file);
  std::array<std::size_t, 4> states{};
  for (std::size_t s = 0; s < states.size(); ++s)
    states[s] = table.required(fmt::format("{}_robot_ticks", kFingerprintStates[s]), file);
  std::vector<ReferenceRun> runs;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const int line = table.line_numbers[r];
    ReferenceRun run;
    run.seed = whole_number(row[seed], file, line, "seed");
    run.last_pickup_s = row[last];
    if (run.last_pickup_s < 0.0)
      throw ConfigError(fmt::format("{}:{}: last_pickup_s must be >= 0", file, line));
    for (std::size_t s = 0; s < states.size(); ++s)
      run.state_ticks[s] =
          static_cast<double>(whole_number(row[states[s]], file, line, kFingerprintStates[s]));
    for (std::size_t c = 0; c < kFingerprintCounters.size(); ++c)
      if (auto column = table.column(kFingerprintCounters[c].column))
        run.counters[c] = row[*column];
    for (const auto& other : runs)
      if (other.seed == run.seed)
        throw ConfigError(fmt::format("{}:{}: seed {} appears twice", file, line, run.seed));
    runs.push_back(std::move(run));
  }
  return runs;
}

/// Attaches every run's pickup times: k = 1 .. count, ascending, the last one its last pickup.
void read_pickups(const fs::path& path, std::vector<ReferenceRun>& runs, std::int64_t count) {
  const NumericTable table = read_numeric_table(path);
  const std::string file = path.string();
  const std::size_t seed = table.required("seed", file);
  const std::size_t k = table.required("k", file);
  const std::size_t time = table.required("pickup_s", file);
  std::map<std::int64_t, ReferenceRun*> by_seed;
  for (auto& run : runs) by_seed[run.seed] = &run;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const int line = table.line_numbers[r];
    const auto run_seed = whole_number(row[seed], file, line, "seed");
    const auto it = by_seed.find(run_seed);
    if (it == by_seed.end())
      throw ConfigError(
          fmt::format("{}:{}: seed {} is not in the runs file", file, line, run_seed));
    auto& times = it->second->pickups_s;
    if (whole_number(row[k], file, line, "k") != static_cast<std::int64_t>(times.size()) + 1 ||
        (!times.empty() && row[time] < times.back()))
      throw ConfigError(fmt::format(
          "{}:{}: pickups of seed {} must come in order k = 1, 2, ... with times ascending", file,
          line, run_seed));
    times.push_back(row[time]);
  }
  for (const auto& run : runs)
    if (static_cast<std::int64_t>(run.pickups_s.size()) != count ||
        run.pickups_s.back() != run.last_pickup_s)
      throw ConfigError(
          fmt::format("{}: seed {} has {} pickups (expected {}, the last at its last_pickup_s {})",
                      file, run.seed, run.pickups_s.size(), count, run.last_pickup_s));
}

std::vector<std::string> string_list(const toml::node_view<const toml::node>& node,
                                     const std::string& where, const char* key) {
  std::vector<std::string> values;
  if (!node) return values;
  const toml::array* array = node.as_array();
  if (!array) throw ConfigError(fmt::format("{}: '{}' must be a list of strings", where, key));
  for (const auto& item : *array) {
    const auto* text = item.as_string();
    if (!text) throw ConfigError(fmt::format("{}: '{}' must be a list of strings", where, key));
    values.push_back(text->get());
  }
  return values;
}

std::string required_string(const toml::table& table, const std::string& where, const char* key) {
  const auto* value = table[key].as_string();
  if (!value) throw ConfigError(fmt::format("{}: missing string '{}'", where, key));
  return value->get();
}

/// Pickups per run: every resource, or the run's stop_after_pickups.
std::int64_t pickups_per_run(const std::vector<std::string>& sets, const std::string& where) {
  SimConfig config;
  for (const auto& assignment : sets) apply_override(config, assignment);
  validate_config(config, where);
  const auto& stop = config.run.stop_after_pickups;
  return stop > 0 ? std::min(stop, config.resources.count) : config.resources.count;
}

}  // namespace

std::vector<double> parse_reference_times(std::istream& in, const std::string& name) {
  std::vector<double> times;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split_commas(line);
    if (fields.size() < 2)
      throw ConfigError(fmt::format("{}:{}: expected 'seed, time_s, ...'", name, line_number));
    const auto value = strict_number(fields[1]);
    if (!value || *value < 0.0)
      throw ConfigError(fmt::format("{}:{}: time_s '{}' is not a number >= 0", name, line_number,
                                    std::string(fields[1])));
    times.push_back(*value);
  }
  if (times.empty()) throw ConfigError(fmt::format("{}: no measurements found", name));
  return times;
}

std::vector<ReferenceConfiguration> load_reference_suite(const std::string& directory) {
  const fs::path dir(directory);
  const fs::path manifest = dir / "manifest.toml";
  open_measurements(manifest);  // a clear message for a missing directory or file
  toml::table root;
  try {
    root = toml::parse_file(manifest.string());
  } catch (const toml::parse_error& e) {
    throw ConfigError(
        fmt::format("{}:{}: {}", manifest.string(), e.source().begin.line, e.description()));
  }
  const toml::array* list = root["configuration"].as_array();
  if (!list || list->empty())
    throw ConfigError(fmt::format("{}: no [[configuration]] found", manifest.string()));
  std::vector<ReferenceConfiguration> suite;
  for (const auto& node : *list) {
    const toml::table* table = node.as_table();
    const std::string where =
        fmt::format("{} (configuration {})", manifest.string(), suite.size() + 1);
    if (!table) throw ConfigError(where + ": not a table");
    ReferenceConfiguration c;
    c.name = required_string(*table, where, "name");
    c.sets = string_list((*table)["set"], where, "set");
    const std::int64_t count = pickups_per_run(c.sets, where);
    c.runs = read_runs(dir / required_string(*table, where, "runs"));
    read_pickups(dir / required_string(*table, where, "pickups"), c.runs, count);
    for (const auto& run : c.runs) c.last_pickups_s.push_back(run.last_pickup_s);
    for (const auto& extra : string_list((*table)["last_pickup_only"], where, "last_pickup_only")) {
      std::istringstream in = open_measurements(dir / extra);
      const auto times = parse_reference_times(in, quote_input((dir / extra).string()));
      c.last_pickups_s.insert(c.last_pickups_s.end(), times.begin(), times.end());
    }
    suite.push_back(std::move(c));
  }
  return suite;
}

}  // namespace sf
