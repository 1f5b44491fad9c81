#pragma once
// The walk over one ARGoS document behind import_argos_text (argos_import.h): what it maps,
// what it explains, what it lists as not mapped. Its methods live in importer.cpp (the
// framework, controller, loop-function and physics elements, one at a time) and
// importer_whole_file.cpp (the arena's robots and the decisions that need the whole file:
// run time, placement, ARPC's tau, the list of what is left). Internal to this folder.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "argos_import/argos_import.h"
#include "config/config.h"

namespace sf::argos_detail {

inline constexpr std::string_view kRoot = "argos-configuration";
/// Grid coordinates are sums of products: allow this much rounding when ARGoS's grid is
/// compared with swarmforage's placements.
inline constexpr double kPositionTolerance_m = 1e-9;
/// ARGoS speeds are wheel speeds in cm/s; swarmforage's in m/s.
inline constexpr double kMetresPerCentimetre = 0.01;

// Reasons shared by several attributes.
inline constexpr const char* kVisualOnly =
    "visualisation only (swarmforage draws with run --replay, frames)";
inline constexpr const char* kNotUnderstood = "not understood by import-argos";

inline std::string_view trimmed(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

inline std::optional<double> parse_real(std::string_view text) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

inline std::optional<std::int64_t> parse_integer(std::string_view text) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

/// 1-based line and column of a byte offset.
inline std::pair<std::size_t, std::size_t> line_column(std::string_view text,
                                                       std::ptrdiff_t offset) {
  const auto end = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text.size())));
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

inline bool near(double a, double b) { return std::abs(a - b) <= kPositionTolerance_m; }

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

/// One <distribute> block of foot-bots, as ARGoS would place it.
struct FootbotBlock {
  pugi::xml_node distribute, position, orientation;
  std::int64_t quantity = 0;
};

/// Walks one document: maps what it understands, records a reason for what it does not, then
/// lists everything neither used nor explained, in document order.
class Importer {
 public:
  explicit Importer(std::string_view source) : source_(source) {}

  ArgosImport run(const pugi::xml_node root);

 private:
  // --- bookkeeping ------------------------------------------------------------------------
  void use(pugi::xml_node node) { used_.insert(node.internal_object()); }
  void use(pugi::xml_attribute attr) { used_.insert(attr.internal_object()); }
  bool used(const void* object) const { return used_.count(object) != 0; }
  /// The element (and everything in it) is listed once with this reason.
  void explain(pugi::xml_node node, std::string reason);
  void explain(pugi::xml_attribute attr, std::string reason);
  static std::string path(pugi::xml_node node);
  static std::string path(pugi::xml_node node, pugi::xml_attribute attr);
  /// "FILE: PATH@attr=value" for errors.
  std::string origin(pugi::xml_node node, pugi::xml_attribute attr) const;
  [[noreturn]] void fail(pugi::xml_node node, pugi::xml_attribute attr,
                         std::string_view expected) const;
  double real(pugi::xml_node node, pugi::xml_attribute attr) const;
  std::int64_t integer(pugi::xml_node node, pugi::xml_attribute attr) const;
  /// "x, y, z" (ARGoS CVector3; `size` numbers).
  std::vector<double> reals(pugi::xml_node node, pugi::xml_attribute attr, std::size_t size) const;
  Vec3 vector3(pugi::xml_node node, pugi::xml_attribute attr) const;
  /// Sets `key` from an attribute (the config's own range check applies) and records it.
  void set(std::string_view key, const ConfigValue& value, std::string source,
           std::string_view origin_text);
  void set_from(std::string_view key, const ConfigValue& value, pugi::xml_node node,
                pugi::xml_attribute attr, std::string_view note = {});
  void set_real(std::string_view key, pugi::xml_node node, pugi::xml_attribute attr,
                double scale = 1.0, std::string_view note = {});

  // --- framework --------------------------------------------------------------------------
  void framework(pugi::xml_node node);
  void experiment(pugi::xml_node node);

  // --- controllers ------------------------------------------------------------------------
  void controllers(pugi::xml_node node);
  void controller(pugi::xml_node node, bool arpc);
  /// The foot-bot devices CPFA declares are the ones swarmforage models (wheels, proximity
  /// ring, positioning; the ground sensor is declared but never read by CPFA-ARGoS).
  void devices(pugi::xml_node node);
  void controller_settings(pugi::xml_node node, bool arpc);

  // --- loop functions ---------------------------------------------------------------------
  void loop_functions(pugi::xml_node node);
  void cpfa_parameters(pugi::xml_node node);
  void loop_settings(pugi::xml_node node);
  void cluster_settings(pugi::xml_node node, pugi::xml_attribute clusters,
                        pugi::xml_attribute width, pugi::xml_attribute length);

  // --- arena ------------------------------------------------------------------------------
  void arena(pugi::xml_node node);
  void distribute(pugi::xml_node node);

  // --- physics ----------------------------------------------------------------------------
  void physics_engines(pugi::xml_node node);

  // --- decisions that need the whole file -------------------------------------------------
  /// ARGoS stops at <experiment length> (0 = never), the loop functions at
  /// MaxSimTimeInSeconds (0 = never): the earlier one.
  void finish_run_time();
  /// Robot count, then swarm.placement where ARGoS's grids put the robots exactly where one
  /// of swarmforage's placements does (or a uniform distribution over the arena = random).
  void finish_placement();
  /// ARGoS's grid: slot i of layout (cols, rows, layers) at centre + ((cols-1)/2 - i % cols,
  /// (rows-1)/2 - i / cols % rows) * distances (space.cpp, GridGenerator).
  bool grid_starts(const FootbotBlock& block, std::vector<Vec3>& starts,
                   std::vector<double>& spacings);
  bool matches(const std::vector<Vec3>& starts, Placement placement, double spacing_m) const;
  void uniform_placement(const FootbotBlock& block);
  void orientation(const FootbotBlock& block);
  void unplaced(std::string_view why);
  /// The authors' MaxClusterRadius is tau in metres; swarmforage's tau is a fraction of the
  /// arena area (tau = fraction x area).
  void finish_arpc_tau();

  // --- the list of what is not mapped -----------------------------------------------------
  void list_unexplained(pugi::xml_node node);
  void note(const std::string& what, std::string_view reason);

  struct Timed {
    pugi::xml_node node;
    pugi::xml_attribute attr;
    double value = 0.0;
  };
  struct Quantity {
    pugi::xml_node node;
    pugi::xml_attribute attr;
  };

  std::string source_;
  SimConfig config_;
  ArgosImport result_;
  ArgosDialect dialect_ = ArgosDialect::kUnknown;
  std::unordered_set<const void*> used_;
  std::unordered_map<const void*, std::string> reasons_;
  bool controller_seen_ = false;
  std::optional<Timed> length_, max_sim_time_, max_cluster_radius_;
  double arena_size_m_ = 0.0;
  std::int64_t robots_ = 0;
  bool placed_one_by_one_ = false;
  std::vector<std::string> robots_sources_;
  std::optional<Quantity> first_quantity_;
  std::vector<FootbotBlock> blocks_;
};

}  // namespace sf::argos_detail
