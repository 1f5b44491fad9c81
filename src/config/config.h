#pragma once
// Experiment configuration: TOML files and --set overrides onto SimConfig. Every key is
// declared once in its params struct (visit_fields); this layer walks those lists.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sim/sim_config.h"

namespace sf {

/// `text` with control characters spelled out (\n, \r, \xHH), so that a message quoting
/// user input (a TOML error echoing a newline, a --set value) stays one line.
std::string one_line(std::string_view text);

/// The most characters of user input (a value, a key, a name, a path) an error quotes.
inline constexpr std::size_t kMaxQuotedChars = 200;
/// `text` as an error quotes it: one_line, then cut to at most kMaxQuotedChars bytes (the
/// last three "...", never inside a UTF-8 sequence).
std::string quote_input(std::string_view text);

/// The longest error line printed: a message that quotes several long inputs keeps its
/// start and its end (what was expected), the middle is cut.
inline constexpr std::size_t kMaxErrorChars = 1000;
/// one_line, then cut to at most kMaxErrorChars bytes.
std::string error_line(std::string_view text);

/// Why `name` cannot name a sweep or an evolution (it is printed in progress lines and
/// reports): control characters, or more than kMaxQuotedChars bytes. nullopt if it can.
std::optional<std::string> name_problem(std::string_view name);
/// The name of a sweep or evolution file that sets none: the file stem, control characters
/// spelled out, cut to kMaxQuotedChars.
std::string default_name(std::string_view path);

/// Bad input. what() is the complete one-line message (file:line, key, expectation);
/// commands print it and exit with status 2.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(error_line(message)) {}
};

/// A value as written by a user (TOML or --set), before it is checked against a field.
using ConfigValue = std::variant<bool, std::int64_t, double, std::string>;

/// kText: a path (stored absolute) or a derived text (`derived` set); "" = unset.
enum class FieldKind { kReal, kInteger, kBoolean, kChoice, kText };

/// One configuration key with its current value, for printing, hashing and store columns.
struct ConfigEntry {
  std::string key;  ///< "section.name"
  FieldKind kind;
  std::string text;     ///< canonical text: shortest round-trip real, integer, true/false, name
  double number = 0.0;  ///< real, integer or boolean value (0/1); unused for choices
  std::string unit;
  std::string doc;
  std::string range;     ///< human-readable expectation, e.g. "a real in (0, 1000] m"
  bool derived = false;  ///< computed by the configuration layer (a file's SHA-256), not set
};

/// Every key of the configuration in section order.
std::vector<ConfigEntry> config_entries(const SimConfig& config);
/// The entry of one key (key, kind, canonical text, number; no documentation), if it exists.
std::optional<ConfigEntry> config_entry(const SimConfig& config, std::string_view key);
/// True if key ("section.name") exists.
bool is_config_key(std::string_view key);

/// Sets one key. `origin` names where the value came from (e.g. "exp.toml:12" or
/// "--set run.seed=x") and starts the error message. A path key's relative value is resolved
/// against `base_folder` (the experiment file's folder; "" = the current directory), stored
/// absolute, and its file is loaded at once (config/layout_input.h) with its SHA-256 in the
/// derived key beside it; "" unsets it.
void set_config_value(SimConfig& config, std::string_view key, const ConfigValue& value,
                      std::string_view origin, std::string_view base_folder = {});

/// The folder relative paths in the file at `file_path` are resolved against ("" for a file
/// in the current directory).
std::string config_folder(std::string_view file_path);

/// Loads defaults + an experiment file (every table = a section; unknown keys rejected).
SimConfig load_config_file(const std::string& path);
/// Parses TOML text (for tests and sweep files); `source_name` is used in messages and its
/// folder resolves relative paths.
SimConfig parse_config_text(std::string_view toml_text, std::string_view source_name);

/// Applies "section.key=value" (value parsed as bool, integer, real or bare string).
void apply_override(SimConfig& config, std::string_view assignment);

/// Cross-field checks (resources fit the arena, robots fit, even tick rate, size limits).
/// Throws ConfigError starting with `origin`.
void validate_config(const SimConfig& config, std::string_view origin);

/// The resolved configuration as TOML (every key, with units as comments).
std::string config_to_toml(const SimConfig& config);
/// Hash of the resolved configuration (all keys, canonical text).
std::uint64_t config_hash(const SimConfig& config);

/// Canonical shortest round-trip text of a real.
std::string format_real(double value);

}  // namespace sf
