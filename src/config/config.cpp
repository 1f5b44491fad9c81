#include "config/config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/config_limits.h"
#include "config/file_io.h"
#include "config/layout_input.h"
#include "core/hash.h"

namespace sf {

std::string one_line(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c != '\t' && (byte < 0x20 || byte == 0x7f))
      out += fmt::format("\\x{:02x}", byte);
    else
      out += c;
  }
  return out;
}

namespace {

/// The longest prefix of `text` of at most `bytes` bytes that does not end inside a UTF-8
/// sequence.
std::string_view utf8_prefix(std::string_view text, std::size_t bytes) {
  if (text.size() <= bytes) return text;
  std::size_t end = bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

/// The longest suffix of at most `bytes` bytes that starts at a UTF-8 sequence.
std::string_view utf8_suffix(std::string_view text, std::size_t bytes) {
  if (text.size() <= bytes) return text;
  std::size_t start = text.size() - bytes;
  while (start < text.size() && (static_cast<unsigned char>(text[start]) & 0xC0) == 0x80) ++start;
  return text.substr(start);
}

}  // namespace

std::string quote_input(std::string_view text) {
  std::string line = one_line(text);
  if (line.size() <= kMaxQuotedChars) return line;
  return std::string(utf8_prefix(line, kMaxQuotedChars - 3)) + "...";
}

std::string error_line(std::string_view text) {
  std::string line = one_line(text);
  if (line.size() <= kMaxErrorChars) return line;
  constexpr std::string_view kCut = " [...] ";
  const std::size_t tail = kMaxErrorChars / 4;
  const std::size_t head = kMaxErrorChars - tail - kCut.size();
  return std::string(utf8_prefix(line, head)) + std::string(kCut) +
         std::string(utf8_suffix(line, tail));
}

std::optional<std::string> name_problem(std::string_view name) {
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f)
      return fmt::format("expected a name without control characters, got \"{}\"",
                         quote_input(name));
  }
  if (name.size() > kMaxQuotedChars)
    return fmt::format("expected a name of at most {} bytes, got {} bytes (\"{}\")",
                       kMaxQuotedChars, name.size(), quote_input(name));
  return std::nullopt;
}

std::string default_name(std::string_view path) {
  return quote_input(std::filesystem::path(std::string(path)).stem().string());
}

std::string format_real(double value) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, end);
  if (std::isfinite(value) && text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

namespace {

std::string describe_range(RealRange r, std::string_view unit) {
  std::string u = unit.empty() ? "" : fmt::format(" {}", unit);
  return fmt::format("a real in {}{}, {}]{}", r.min_exclusive ? "(" : "[", format_real(r.min),
                     format_real(r.max), u);
}
std::string describe_range(IntRange r) {
  return fmt::format("an integer in [{}, {}]", r.min, r.max);
}
std::string describe_choice(std::span<const std::string_view> names) {
  std::string text = "one of";
  for (size_t i = 0; i < names.size(); ++i)
    text += fmt::format("{}\"{}\"", i == 0 ? " " : ", ", names[i]);
  return text;
}

std::string value_text(const ConfigValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>)
          return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>)
          return std::to_string(v);
        else if constexpr (std::is_same_v<T, double>)
          return format_real(v);
        else
          return fmt::format("\"{}\"", quote_input(v));
      },
      value);
}

/// Walks every field of every section, calling the visitor with "section." prefixed keys.
class PrefixedVisitor : public FieldVisitor {
 public:
  std::string section;
};

class EntryCollector final : public PrefixedVisitor {
 public:
  std::vector<ConfigEntry> entries;
  void real(std::string_view key, double& value, RealRange range, std::string_view unit,
            std::string_view doc) override {
    entries.push_back({full(key), FieldKind::kReal, format_real(value), value, std::string(unit),
                       std::string(doc), describe_range(range, unit)});
  }
  void integer(std::string_view key, std::int64_t& value, IntRange range,
               std::string_view doc) override {
    entries.push_back({full(key), FieldKind::kInteger, std::to_string(value),
                       static_cast<double>(value), "", std::string(doc), describe_range(range)});
  }
  void boolean(std::string_view key, bool& value, std::string_view doc) override {
    entries.push_back({full(key), FieldKind::kBoolean, value ? "true" : "false", value ? 1.0 : 0.0,
                       "", std::string(doc), "true or false"});
  }
  void choice(std::string_view key, int& index, std::span<const std::string_view> names,
              std::string_view doc) override {
    entries.push_back({full(key), FieldKind::kChoice, std::string(names[index]), 0.0, "",
                       std::string(doc), describe_choice(names)});
  }
  void text(std::string_view key, std::string& value, TextKind kind,
            std::string_view doc) override {
    const bool derived = kind == TextKind::kDerived;
    entries.push_back({full(key), FieldKind::kText, value, 0.0, "", std::string(doc),
                       derived ? "derived, not set" : "a file path, or \"\" for none", derived});
  }

 private:
  std::string full(std::string_view key) const { return fmt::format("{}.{}", section, key); }
};

/// The entry of one key only (config_entries builds every key's, with its documentation).
class OneEntryCollector final : public PrefixedVisitor {
 public:
  explicit OneEntryCollector(std::string_view key) : key_(key) {}
  std::optional<ConfigEntry> entry;
  void real(std::string_view key, double& value, RealRange, std::string_view,
            std::string_view) override {
    if (matches(key)) set(FieldKind::kReal, format_real(value), value);
  }
  void integer(std::string_view key, std::int64_t& value, IntRange, std::string_view) override {
    if (matches(key)) set(FieldKind::kInteger, std::to_string(value), static_cast<double>(value));
  }
  void boolean(std::string_view key, bool& value, std::string_view) override {
    if (matches(key)) set(FieldKind::kBoolean, value ? "true" : "false", value ? 1.0 : 0.0);
  }
  void choice(std::string_view key, int& index, std::span<const std::string_view> names,
              std::string_view) override {
    if (matches(key)) set(FieldKind::kChoice, std::string(names[index]), 0.0);
  }
  void text(std::string_view key, std::string& value, TextKind kind, std::string_view) override {
    if (matches(key)) {
      set(FieldKind::kText, value, 0.0);
      entry->derived = kind == TextKind::kDerived;
    }
  }

 private:
  void set(FieldKind kind, std::string text, double number) {
    ConfigEntry e;
    e.key = key_;
    e.kind = kind;
    e.text = std::move(text);
    e.number = number;
    entry = std::move(e);
  }
  bool matches(std::string_view key) const {
    return key_.size() == section.size() + 1 + key.size() &&
           key_.compare(0, section.size(), section) == 0 && key_[section.size()] == '.' &&
           key_.compare(section.size() + 1, std::string::npos, key) == 0;
  }
  std::string key_;
};

class FieldSetter final : public PrefixedVisitor {
 public:
  FieldSetter(std::string_view target_key, const ConfigValue& value, std::string_view origin,
              std::string_view base_folder)
      : target_(target_key), value_(value), origin_(origin), base_(base_folder) {}
  bool found = false;

  void real(std::string_view key, double& field, RealRange range, std::string_view unit,
            std::string_view) override {
    if (!matches(key)) return;
    double v;
    if (auto* d = std::get_if<double>(&value_))
      v = *d;
    else if (auto* i = std::get_if<std::int64_t>(&value_))
      v = static_cast<double>(*i);
    else
      fail(describe_range(range, unit));
    const bool below = range.min_exclusive ? !(v > range.min) : !(v >= range.min);
    if (!std::isfinite(v) || below || v > range.max) fail(describe_range(range, unit));
    field = v == 0.0 ? 0.0 : v;  // -0.0 is 0.0: one value, one canonical text, one hash
  }
  void integer(std::string_view key, std::int64_t& field, IntRange range,
               std::string_view) override {
    if (!matches(key)) return;
    auto* i = std::get_if<std::int64_t>(&value_);
    if (!i || *i < range.min || *i > range.max) fail(describe_range(range));
    field = *i;
  }
  void boolean(std::string_view key, bool& field, std::string_view) override {
    if (!matches(key)) return;
    auto* b = std::get_if<bool>(&value_);
    if (!b) fail("true or false");
    field = *b;
  }
  void choice(std::string_view key, int& index, std::span<const std::string_view> names,
              std::string_view) override {
    if (!matches(key)) return;
    auto* s = std::get_if<std::string>(&value_);
    if (s)
      for (size_t n = 0; n < names.size(); ++n)
        if (names[n] == *s) {
          index = static_cast<int>(n);
          return;
        }
    fail(describe_choice(names));
  }
  void text(std::string_view key, std::string& field, TextKind kind, std::string_view) override {
    if (!matches(key)) return;
    if (kind == TextKind::kDerived)
      throw ConfigError(fmt::format(
          "{}: key '{}' is derived from the content of the file its key names; set that key",
          origin_, target_));
    auto* s = std::get_if<std::string>(&value_);
    if (!s) fail("a file path (a string), or \"\" for none");
    field = s->empty() ? std::string() : resolve_path(*s);
    path_set = true;
  }
  bool path_set = false;  ///< a path key was set: its file is to be (re)loaded

 private:
  std::string resolve_path(const std::string& path) const {
    namespace fs = std::filesystem;
    const fs::path given(path);
    const fs::path joined = given.is_absolute() || base_.empty() ? given : fs::path(base_) / given;
    std::error_code ec;
    const fs::path absolute = fs::absolute(joined, ec);
    return (ec ? joined : absolute).lexically_normal().string();
  }
  bool matches(std::string_view key) {
    if (target_.size() != section.size() + 1 + key.size()) return false;
    if (target_.compare(0, section.size(), section) != 0 || target_[section.size()] != '.')
      return false;
    if (target_.compare(section.size() + 1, std::string_view::npos, key) != 0) return false;
    found = true;
    return true;
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw ConfigError(fmt::format("{}: key '{}': expected {}, got {}", origin_, target_, expected,
                                  value_text(value_)));
  }
  std::string target_;
  const ConfigValue& value_;
  std::string origin_;
  std::string base_;
};

/// Loads the file a path key names into the plain data the world uses, with its digest;
/// "" clears both. Errors name the key and the file.
void load_path_key(SimConfig& config, std::string_view key, std::string_view origin) {
  ResourceParams& r = config.resources;
  try {
    if (key == "resources.file") {
      LoadedPoints loaded = r.file.empty() ? LoadedPoints{} : load_layout_csv(r.file);
      r.file_points = std::move(loaded.points);
      r.file_sha256 = std::move(loaded.sha256);
    } else if (key == "resources.density_mask") {
      LoadedMask loaded = r.density_mask.empty() ? LoadedMask{} : load_density_mask(r.density_mask);
      r.mask = std::move(loaded.mask);
      r.density_mask_sha256 = std::move(loaded.sha256);
    }
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: key '{}': {}", origin, key, e.what()));
  }
}

template <class Visitor>
void visit_all(SimConfig& config, Visitor& visitor) {
  config.for_each_section([&](std::string_view name, auto& section) {
    visitor.section = std::string(name);
    section.visit_fields(visitor);
  });
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const size_t substitution = diagonal + (a[i - 1] != b[j - 1] ? 1 : 0);
      row[j] = std::min(std::min(row[j] + 1, row[j - 1] + 1), substitution);
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string unknown_key_message(std::string_view origin, std::string_view key) {
  std::string best;
  size_t best_distance = 4;  // suggest only close matches
  static const std::vector<ConfigEntry> entries = config_entries(SimConfig{});
  for (const auto& entry : entries) {
    // A distance below 4 needs lengths within 3 of each other (and a long key costs time).
    if (key.size() > entry.key.size() + 3 || entry.key.size() > key.size() + 3) continue;
    const size_t d = edit_distance(key, entry.key);
    if (d < best_distance) best_distance = d, best = entry.key;
  }
  std::string hint = best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best);
  return fmt::format("{}: unknown key '{}'{}", origin, quote_input(key), hint);
}

std::string node_origin(std::string_view source, const toml::node& node) {
  const auto& where = node.source().begin;
  return where.line ? fmt::format("{}:{}", quote_input(source), where.line) : quote_input(source);
}

ConfigValue value_from_node(const toml::node& node, std::string_view origin, std::string_view key) {
  if (auto v = node.as_boolean()) return v->get();
  if (auto v = node.as_integer()) return v->get();
  if (auto v = node.as_floating_point()) return v->get();
  if (auto v = node.as_string()) return v->get();
  throw ConfigError(fmt::format("{}: key '{}': expected a single value, got a {}", origin, key,
                                node.is_array() ? "list" : "table"));
}

void apply_table(SimConfig& config, const toml::table& root, std::string_view source) {
  const std::string folder = config_folder(source);
  for (const auto& [section_key, section_node] : root) {
    const std::string origin = node_origin(source, section_node);
    const auto* section = section_node.as_table();
    if (!section)
      throw ConfigError(fmt::format("{}: '{}' must be a [section] table (keys are section.name)",
                                    origin, quote_input(section_key.str())));
    for (const auto& [key, node] : *section) {
      const std::string full = fmt::format("{}.{}", section_key.str(), key.str());
      const std::string key_origin = node_origin(source, node);
      if (!is_config_key(full)) throw ConfigError(unknown_key_message(key_origin, full));
      set_config_value(config, full, value_from_node(node, key_origin, full), key_origin, folder);
    }
  }
}

}  // namespace

std::vector<ConfigEntry> config_entries(const SimConfig& config) {
  SimConfig copy = config;  // visit_fields takes non-const refs; never writes in the collector
  EntryCollector collector;
  visit_all(copy, collector);
  return collector.entries;
}

std::optional<ConfigEntry> config_entry(const SimConfig& config, std::string_view key) {
  SimConfig copy = config;
  OneEntryCollector collector(key);
  visit_all(copy, collector);
  return collector.entry;
}

bool is_config_key(std::string_view key) {
  static const std::vector<ConfigEntry> entries = config_entries(SimConfig{});
  for (const auto& e : entries)
    if (e.key == key) return true;
  return false;
}

void set_config_value(SimConfig& config, std::string_view key, const ConfigValue& value,
                      std::string_view origin, std::string_view base_folder) {
  FieldSetter setter(key, value, origin, base_folder);
  visit_all(config, setter);
  if (!setter.found) throw ConfigError(unknown_key_message(origin, key));
  if (setter.path_set) load_path_key(config, key, origin);
}

std::string config_folder(std::string_view file_path) {
  return std::filesystem::path(std::string(file_path)).parent_path().string();
}

SimConfig parse_config_text(std::string_view toml_text, std::string_view source_name) {
  SimConfig config;
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw ConfigError(fmt::format("{}:{}:{}: TOML syntax error: {}", quote_input(source_name),
                                  where.line, where.column, quote_input(e.description())));
  }
  apply_table(config, root, source_name);
  return config;
}

SimConfig load_config_file(const std::string& path) {
  return parse_config_text(read_input_file(path, "experiment file"), path);
}

ConfigValue parse_cli_value(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  std::int64_t integer = 0;
  auto [iend, iec] = std::from_chars(text.data(), text.data() + text.size(), integer);
  if (iec == std::errc() && iend == text.data() + text.size() && !text.empty()) return integer;
  double real = 0.0;
  auto [rend, rec] = std::from_chars(text.data(), text.data() + text.size(), real);
  if (rec == std::errc() && rend == text.data() + text.size() && !text.empty()) return real;
  if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
      text.back() == text.front())
    text = text.substr(1, text.size() - 2);
  return std::string(text);
}

void apply_override(SimConfig& config, std::string_view assignment) {
  const std::string origin = fmt::format("--set {}", quote_input(assignment));
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw ConfigError(fmt::format("{}: expected KEY=VALUE, e.g. --set arena.size_m=10", origin));
  const std::string_view key = assignment.substr(0, eq);
  if (!is_config_key(key)) throw ConfigError(unknown_key_message(origin, key));
  set_config_value(config, key, parse_cli_value(assignment.substr(eq + 1)), origin);
}

void validate_config(const SimConfig& config, std::string_view origin) {
  if (auto problem = config_problem(config))
    throw ConfigError(fmt::format("{}: {}", origin, *problem));
}

namespace {

/// A TOML basic string: quotes, backslashes and control characters escaped.
std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += fmt::format("\\{}", c);
    else if (byte < 0x20 || byte == 0x7f)
      out += fmt::format("\\u{:04x}", byte);
    else
      out += c;
  }
  return out + "\"";
}

}  // namespace

std::string config_to_toml(const SimConfig& config) {
  std::string out;
  std::string section;
  for (const auto& e : config_entries(config)) {
    const auto dot = e.key.find('.');
    const std::string this_section = e.key.substr(0, dot);
    if (this_section != section) {
      out += fmt::format("{}[{}]\n", section.empty() ? "" : "\n", this_section);
      section = this_section;
    }
    const bool quoted = e.kind == FieldKind::kChoice || e.kind == FieldKind::kText;
    const std::string value = quoted ? toml_string(e.text) : e.text;
    const std::string unit = e.unit.empty() ? "" : fmt::format(" [{}]", e.unit);
    // A derived key is a comment: the printed configuration loads back as an experiment file.
    out += fmt::format("{}{} = {}  #{} {}\n", e.derived ? "# " : "", e.key.substr(dot + 1), value,
                       unit, e.doc);
  }
  return out;
}

std::uint64_t config_hash(const SimConfig& config) {
  std::uint64_t hash = fnv1a64("swarmforage-config-v1");
  for (const auto& e : config_entries(config)) hash = fnv1a64(e.key + "=" + e.text + "\n", hash);
  return hash;
}

}  // namespace sf
