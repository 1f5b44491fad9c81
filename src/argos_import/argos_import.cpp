#include "argos_import/argos_import.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "config/config.h"
#include "config/file_io.h"
#include "core/rng.h"
#include "world/start_placement.h"
#include "world/world_params.h"

namespace sf {
namespace {

constexpr std::string_view kRoot = "argos-configuration";
/// Grid coordinates are sums of products: allow this much rounding when ARGoS's grid is
/// compared with swarmforage's placements.
constexpr double kPositionTolerance_m = 1e-9;
/// ARGoS speeds are wheel speeds in cm/s; swarmforage's in m/s.
constexpr double kMetresPerCentimetre = 0.01;

// Reasons shared by several attributes.
constexpr const char* kVisualOnly =
    "visualisation only (swarmforage draws with run --replay, frames)";
constexpr const char* kNotUnderstood = "not understood by import-argos";

std::string_view trimmed(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

std::optional<double> parse_real(std::string_view text) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

/// 1-based line and column of a byte offset.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::ptrdiff_t offset) {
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

bool near(double a, double b) { return std::abs(a - b) <= kPositionTolerance_m; }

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

  ArgosImport run(const pugi::xml_node root) {
    use(root);
    for (pugi::xml_node child : root.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string_view name = child.name();
      if (name == "framework") {
        framework(child);
      } else if (name == "controllers") {
        controllers(child);
      } else if (name == "loop_functions") {
        loop_functions(child);
      } else if (name == "arena") {
        arena(child);
      } else if (name == "physics_engines") {
        physics_engines(child);
      } else if (name == "media" || name == "visualization") {
        use(child);
        for (pugi::xml_node item : child.children())
          if (item.type() == pugi::node_element)
            explain(item, name == "media" ? "no media: CPFA uses no range-and-bearing, LEDs or "
                                            "cameras"
                                          : kVisualOnly);
      }
    }
    finish_run_time();
    finish_placement();
    finish_arpc_tau();
    list_unexplained(root);
    result_.dialect = dialect_;
    result_.config = config_;
    return std::move(result_);
  }

 private:
  // --- bookkeeping ------------------------------------------------------------------------
  void use(pugi::xml_node node) { used_.insert(node.internal_object()); }
  void use(pugi::xml_attribute attr) { used_.insert(attr.internal_object()); }
  bool used(const void* object) const { return used_.count(object) != 0; }
  /// The element (and everything in it) is listed once with this reason.
  void explain(pugi::xml_node node, std::string reason) {
    reasons_[node.internal_object()] = std::move(reason);
  }
  void explain(pugi::xml_attribute attr, std::string reason) {
    reasons_[attr.internal_object()] = std::move(reason);
  }

  static std::string path(pugi::xml_node node) {
    std::vector<std::string> parts;
    for (; node && node.type() == pugi::node_element; node = node.parent()) {
      std::size_t index = 0, same = 0;
      for (pugi::xml_node sibling : node.parent().children(node.name())) {
        ++same;
        if (sibling == node) index = same;
      }
      parts.push_back(same > 1 ? fmt::format("{}[{}]", node.name(), index) : node.name());
    }
    std::string text;
    for (auto part = parts.rbegin(); part != parts.rend(); ++part) text += "/" + *part;
    return text;
  }
  static std::string path(pugi::xml_node node, pugi::xml_attribute attr) {
    return fmt::format("{}@{}={}", path(node), attr.name(), std::string(trimmed(attr.value())));
  }
  /// "FILE: PATH@attr=value" for errors.
  std::string origin(pugi::xml_node node, pugi::xml_attribute attr) const {
    return fmt::format("{}: {}", quote_input(source_), quote_input(path(node, attr)));
  }

  [[noreturn]] void fail(pugi::xml_node node, pugi::xml_attribute attr,
                         std::string_view expected) const {
    throw ConfigError(fmt::format("{}: expected {}", origin(node, attr), expected));
  }
  double real(pugi::xml_node node, pugi::xml_attribute attr) const {
    if (auto value = parse_real(attr.value())) return *value;
    fail(node, attr, "a number");
  }
  std::int64_t integer(pugi::xml_node node, pugi::xml_attribute attr) const {
    if (auto value = parse_integer(attr.value())) return *value;
    fail(node, attr, "an integer");
  }
  /// "x, y, z" (ARGoS CVector3; `size` numbers).
  std::vector<double> reals(pugi::xml_node node, pugi::xml_attribute attr, std::size_t size) const {
    std::vector<double> values;
    std::string_view text = attr.value();
    while (true) {
      const auto comma = text.find(',');
      auto value = parse_real(text.substr(0, comma));
      if (!value) break;
      values.push_back(*value);
      if (comma == std::string_view::npos) {
        if (values.size() == size) return values;
        break;
      }
      text.remove_prefix(comma + 1);
    }
    fail(node, attr, fmt::format("{} comma-separated numbers", size));
  }
  Vec3 vector3(pugi::xml_node node, pugi::xml_attribute attr) const {
    const auto v = reals(node, attr, 3);
    return {v[0], v[1], v[2]};
  }

  /// Sets `key` from an attribute (the config's own range check applies) and records it.
  void set(std::string_view key, const ConfigValue& value, std::string source,
           std::string_view origin_text) {
    set_config_value(config_, key, value, origin_text);
    const auto entry = config_entry(config_, key);
    const std::string text =
        entry->kind == FieldKind::kChoice ? fmt::format("\"{}\"", entry->text) : entry->text;
    for (auto& existing : result_.keys)
      if (existing.key == key) {
        existing = {std::string(key), text, std::move(source)};
        return;
      }
    result_.keys.push_back({std::string(key), text, std::move(source)});
  }
  void set_from(std::string_view key, const ConfigValue& value, pugi::xml_node node,
                pugi::xml_attribute attr, std::string_view note = {}) {
    use(attr);
    std::string source = path(node, attr);
    if (!note.empty()) source += fmt::format(" ({})", note);
    set(key, value, std::move(source), origin(node, attr));
  }
  void set_real(std::string_view key, pugi::xml_node node, pugi::xml_attribute attr,
                double scale = 1.0, std::string_view note = {}) {
    set_from(key, real(node, attr) * scale, node, attr, note);
  }

  // --- framework --------------------------------------------------------------------------
  void framework(pugi::xml_node node) {
    use(node);
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string_view name = child.name();
      if (name == "system") {
        use(child);
        if (auto threads = child.attribute("threads"))
          explain(threads, "execution setting: results do not depend on it (run -j, sweep --jobs)");
      } else if (name == "experiment") {
        experiment(child);
      }
    }
  }

  void experiment(pugi::xml_node node) {
    use(node);
    if (auto tps = node.attribute("ticks_per_second"))
      set_from("run.ticks_per_second", integer(node, tps), node, tps);
    if (auto length = node.attribute("length")) {
      use(length);
      length_ = {node, length, real(node, length)};
    }
    if (auto seed = node.attribute("random_seed")) {
      const std::int64_t value = integer(node, seed);
      if (value == 0)
        explain(seed,
                "0: ARGoS seeds from the clock; run.seed keeps its default (swarmforage "
                "runs are always seeded)");
      else
        set_from("run.seed", value, node, seed);
    }
  }

  // --- controllers ------------------------------------------------------------------------
  void controllers(pugi::xml_node node) {
    use(node);
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string_view name = child.name();
      const bool known = name == "CPFA_controller" || name == "Cluster_controller";
      if (!known) {
        explain(child,
                "a controller swarmforage does not have (CPFA_controller and "
                "Cluster_controller are imported)");
      } else if (controller_seen_) {
        explain(child, "a second controller: swarmforage runs one controller for all robots");
      } else {
        controller_seen_ = true;
        controller(child, name == "Cluster_controller");
      }
    }
  }

  void controller(pugi::xml_node node, bool arpc) {
    use(node);
    for (const char* structural : {"id", "library"})
      if (auto attr = node.attribute(structural)) use(attr);
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string_view name = child.name();
      if (name == "actuators" || name == "sensors") {
        devices(child);
      } else if (name == "params") {
        use(child);
        if (auto settings = child.child("settings")) controller_settings(settings, arpc);
      }
    }
  }

  /// The foot-bot devices CPFA declares are the ones swarmforage models (wheels, proximity
  /// ring, positioning; the ground sensor is declared but never read by CPFA-ARGoS).
  void devices(pugi::xml_node node) {
    use(node);
    for (pugi::xml_node device : node.children()) {
      if (device.type() != pugi::node_element) continue;
      const std::string_view name = device.name();
      if (name != "differential_steering" && name != "footbot_proximity" && name != "positioning" &&
          name != "footbot_motor_ground") {
        explain(device,
                "a device swarmforage's foot-bot does not have (it models the wheels, "
                "the proximity ring and ground-truth positioning)");
        continue;
      }
      use(device);
      if (auto implementation = device.attribute("implementation")) use(implementation);
      if (auto rays = device.attribute("show_rays")) explain(rays, kVisualOnly);
    }
  }

  void controller_settings(pugi::xml_node node, bool arpc) {
    use(node);
    for (pugi::xml_attribute attr : node.attributes()) {
      const std::string_view name = attr.name();
      if (name == "TargetDistanceTolerance") {
        set_real("motion.target_distance_tolerance_m", node, attr);
      } else if (name == "TargetAngleTolerance") {
        set_real("motion.target_angle_tolerance_rad", node, attr);
      } else if (name == "NestDistanceTolerance") {
        set_real("motion.nest_distance_tolerance_m", node, attr);
      } else if (name == "NestAngleTolerance") {
        set_real("motion.nest_angle_tolerance_rad", node, attr);
      } else if (name == "FoodDistanceTolerance") {
        set_real("cpfa.food_detection_radius_m", node, attr);
      } else if (name == "SearchStepSize") {
        // One length in the reference: search and survey steps and the avoidance back-off.
        set_real("cpfa.search_step_m", node, attr);
        set_real("motion.avoidance_step_m", node, attr);
      } else if (name == "RobotForwardSpeed") {
        set_real("motion.forward_speed_mps", node, attr, kMetresPerCentimetre, "cm/s -> m/s");
      } else if (name == "RobotRotationSpeed") {
        set_real("motion.rotation_speed_mps", node, attr, kMetresPerCentimetre, "cm/s -> m/s");
      } else if (name == "DestinationNoiseStdev") {
        set_real("motion.destination_noise_stdev", node, attr);
      } else if (name == "PositionNoiseStdev") {
        explain(attr, "read but never used by CPFA-ARGoS (its position noise is commented out)");
      } else if (name == "ResultsDirectoryPath") {
        explain(attr,
                "CPFA-ARGoS writes no file there; swarmforage writes where run and sweep "
                "are told");
      } else if (arpc && name == "VisitedLocationTolerance") {
        set_real("arpc.alpha_m", node, attr);
      } else if (arpc && name == "RecordingFrequency") {
        set_real("arpc.rho_s", node, attr, 1.0, "a period in s despite its name");
      } else if (arpc && name == "MaxVisitedLocations") {
        set_from("arpc.lambda", integer(node, attr), node, attr);
      } else if (arpc && name == "MaxClusterRadius") {
        use(attr);
        max_cluster_radius_ = {node, attr, real(node, attr)};
      } else if (arpc && name == "MaxSpiralCollisions") {
        explain(attr, "the authors' newest controller (ddeaa0d) no longer uses it");
      }
    }
  }

  // --- loop functions ---------------------------------------------------------------------
  void loop_functions(pugi::xml_node node) {
    const std::string_view label = node.attribute("label").value();
    if (label == "CPFA_loop_functions" || (label.empty() && node.child("CPFA"))) {
      dialect_ = ArgosDialect::kCpfa;
    } else if (label == "Cluster_loop_functions" || (label.empty() && node.child("Cluster"))) {
      dialect_ = ArgosDialect::kArpcAuthors;
    } else {
      explain(node, fmt::format("loop functions '{}' are neither CPFA-ARGoS's nor the ARPC "
                                "authors' (swarm.algorithm keeps its default)",
                                quote_input(label)));
      return;
    }
    use(node);
    const auto label_attr = node.attribute("label");
    if (auto library = node.attribute("library")) use(library);
    const std::string source =
        label_attr ? path(node, label_attr) : path(node) + " (its <CPFA>/<Cluster> node)";
    if (label_attr) use(label_attr);
    const std::string where = fmt::format("{}: {}", quote_input(source_), quote_input(source));
    if (dialect_ == ArgosDialect::kCpfa) {
      set("swarm.algorithm", std::string("cpfa"), source, where);
    } else {
      set("swarm.algorithm", std::string("arpc"), source, where);
      set("arpc.variant", std::string("authors-code"), source, where);
    }
    // Both loop functions end a run when the food list is empty: at the last pickup.
    set("run.end_condition", std::string("last-pickup"), source + " (ends at the last pickup)",
        where);
    const char* parameters = dialect_ == ArgosDialect::kCpfa ? "CPFA" : "Cluster";
    if (auto evolvable = node.child(parameters)) cpfa_parameters(evolvable);
    if (auto settings = node.child("settings")) loop_settings(settings);
  }

  void cpfa_parameters(pugi::xml_node node) {
    use(node);
    static const std::map<std::string_view, std::string_view> kKeys = {
        {"ProbabilityOfSwitchingToSearching", "cpfa.prob_switch_to_search"},
        {"ProbabilityOfReturningToNest", "cpfa.prob_return_to_nest"},
        {"UninformedSearchVariation", "cpfa.uninformed_search_variation_deg"},
        {"RateOfInformedSearchDecay", "cpfa.rate_informed_search_decay"},
        {"RateOfSiteFidelity", "cpfa.rate_site_fidelity"},
        {"RateOfLayingPheromone", "cpfa.rate_laying_pheromone"},
        {"RateOfPheromoneDecay", "cpfa.rate_pheromone_decay"},
    };
    for (pugi::xml_attribute attr : node.attributes()) {
      const std::string_view name = attr.name();
      if (auto key = kKeys.find(name); key != kKeys.end()) {
        set_real(key->second, node, attr, 1.0,
                 name == "UninformedSearchVariation" ? "degrees in both" : "");
      } else if (name == "PrintFinalScore") {
        explain(attr, "output option: swarmforage run prints its result (--json for all of it)");
      } else if (name == "ProbabilityOfSearchingLowClusters" &&
                 dialect_ == ArgosDialect::kArpcAuthors) {
        explain(attr,
                "no key: the authors' code uses 1 / PoissonCDF(k, it), about 1 for small "
                "values; arpc.repulsion_ramp_s sets the ramp that decides");
      }
    }
  }

  void loop_settings(pugi::xml_node node) {
    use(node);
    std::int64_t distribution = 2;  // CPFA-ARGoS's constructor default (power law)
    if (auto attr = node.attribute("FoodDistribution")) {
      distribution = integer(node, attr);
      if (distribution < 0 || distribution > 2)
        fail(node, attr, "0 (random), 1 (cluster) or 2 (power law)");
      static constexpr const char* kNames[] = {"random", "clustered", "powerlaw"};
      set_from("resources.distribution", std::string(kNames[distribution]), node, attr,
               fmt::format("{} = {}", distribution, kNames[distribution]));
    }
    const bool clustered = distribution == 1;
    const std::int64_t repeats = [&]() -> std::int64_t {
      auto attr = node.attribute("MaxSimCounter");
      return attr ? integer(node, attr) : 1;
    }();
    pugi::xml_attribute clusters, width, length;
    for (pugi::xml_attribute attr : node.attributes()) {
      const std::string_view name = attr.name();
      if (name == "MaxSimTimeInSeconds") {
        use(attr);
        max_sim_time_ = {node, attr, real(node, attr)};
      } else if (name == "MaxSimCounter") {
        if (repeats == 1)
          use(attr);
        else
          explain(attr, "repeats within one ARGoS run: use a sweep's replicates");
      } else if (name == "VariableFoodPlacement") {
        if (repeats <= 1)
          use(attr);  // only decides whether repeats share a layout
        else
          explain(attr,
                  "layouts shared by MaxSimCounter repeats: each swarmforage run draws "
                  "its layout from run.seed");
      } else if (name == "OutputData") {
        explain(attr, "read but never used by CPFA-ARGoS");
      } else if (name == "DrawDensityRate") {
        explain(attr, "not read by CPFA-ARGoS (trail drawing)");
      } else if (name == "DrawIDs" || name == "DrawTrails" || name == "DrawTargetRays" ||
                 name == "NestElevation") {
        explain(attr, kVisualOnly);
      } else if (name == "FoodItemCount") {
        if (clustered)
          explain(attr,
                  "CPFA-ARGoS overwrites it for clusters with NumberOfClusters x "
                  "ClusterWidthX x ClusterLengthY");
        else
          set_from("resources.count", integer(node, attr), node, attr);
      } else if (name == "NumberOfClusters" || name == "ClusterWidthX" ||
                 name == "ClusterLengthY") {
        if (!clustered) {
          explain(attr, fmt::format("not used by FoodDistribution = {}", distribution));
        } else if (name == "NumberOfClusters") {
          clusters = attr;
        } else if (name == "ClusterWidthX") {
          width = attr;
        } else {
          length = attr;
        }
      } else if (name == "PowerRank") {
        explain(attr, "not read by CPFA-ARGoS: the rank follows from FoodItemCount");
      } else if (name == "FoodRadius") {
        set_real("resources.item_radius_m", node, attr);
      } else if (name == "NestRadius") {
        if (std::abs(real(node, attr) - kNestRadius_m) <= kPositionTolerance_m)
          use(attr);
        else
          explain(attr, fmt::format("swarmforage's nest radius is fixed at {} m (CPFA-ARGoS "
                                    "ignores this attribute and uses {} m too)",
                                    kNestRadius_m, kNestRadius_m));
      }
    }
    if (clustered) cluster_settings(node, clusters, width, length);
  }

  void cluster_settings(pugi::xml_node node, pugi::xml_attribute clusters,
                        pugi::xml_attribute width, pugi::xml_attribute length) {
    // CPFA-ARGoS's constructor defaults when an attribute is missing.
    const std::int64_t n = clusters ? integer(node, clusters) : 4;
    const std::int64_t w = width ? integer(node, width) : 8;
    const std::int64_t l = length ? integer(node, length) : 8;
    if (clusters) set_from("resources.cluster_count", n, node, clusters);
    if (w != l) {
      for (auto attr : {width, length})
        if (attr)
          explain(attr, fmt::format("{} x {} clusters: swarmforage's clusters are square", w, l));
    } else if (width) {
      set_from("resources.cluster_side", w, node, width);
      if (length) use(length);
    }
    if (n > 0 && w > 0 && l > 0 && n <= 1'000'000 && w * l <= 1'000'000) {
      const std::string source = fmt::format(
          "{} x {} x {} (NumberOfClusters x ClusterWidthX x "
          "ClusterLengthY)",
          n, w, l);
      set("resources.count", n * w * l, source,
          fmt::format("{}: {}", quote_input(source_), quote_input(path(node))));
    }
  }

  // --- arena ------------------------------------------------------------------------------
  void arena(pugi::xml_node node) {
    use(node);
    if (auto size = node.attribute("size")) {
      const Vec3 v = vector3(node, size);
      if (std::abs(v.x - v.y) <= kPositionTolerance_m) {
        set_from("arena.size_m", v.x, node, size, "x = y; z is height");
        arena_size_m_ = v.x;
      } else {
        explain(size,
                "a non-square arena: swarmforage's arena is square (arena.size_m keeps "
                "its default)");
      }
    }
    if (auto center = node.attribute("center")) {
      const Vec3 c = vector3(node, center);
      if (near(c.x, 0.0) && near(c.y, 0.0))
        use(center);
      else
        explain(center, "an arena not centred at (0, 0): CPFA-ARGoS and swarmforage assume it is");
    }
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      const std::string_view name = child.name();
      if (name == "floor") {
        explain(child, "the floor picture only (CPFA-ARGoS draws the nest and food on it)");
      } else if (name == "distribute") {
        distribute(child);
      } else if (name == "foot-bot") {
        use(child);
        ++robots_;
        placed_one_by_one_ = true;
        explain(child,
                "a robot placed one by one: swarmforage places robots by swarm.placement "
                "(it is counted in swarm.robots)");
      } else if (name == "box" || name == "cylinder" || name == "light") {
        explain(child, "swarmforage's arena has no obstacles, walls or lights");
      }
    }
  }

  void distribute(pugi::xml_node node) {
    const pugi::xml_node entity = node.child("entity");
    const pugi::xml_node footbot = entity.child("foot-bot");
    if (!entity || !footbot) {
      explain(node, "only foot-bots are simulated (no obstacles, walls or other robots)");
      return;
    }
    use(node);
    use(entity);
    use(footbot);
    FootbotBlock block{node, node.child("position"), node.child("orientation"), 0};
    if (auto quantity = entity.attribute("quantity")) {
      use(quantity);
      block.quantity = integer(entity, quantity);
      if (block.quantity < 0) fail(entity, quantity, "a count >= 0");
      robots_ += block.quantity;
      robots_sources_.push_back(path(entity, quantity));
      if (!first_quantity_) first_quantity_ = {entity, quantity};
    }
    if (auto trials = entity.attribute("max_trials")) use(trials);  // ARGoS's retry limit
    if (auto id = footbot.attribute("id")) use(id);
    if (auto controller = footbot.child("controller")) {
      use(controller);
      if (auto config = controller.attribute("config")) use(config);
    }
    blocks_.push_back(block);
  }

  // --- physics ----------------------------------------------------------------------------
  void physics_engines(pugi::xml_node node) {
    use(node);
    for (pugi::xml_node engine : node.children()) {
      if (engine.type() != pugi::node_element) continue;
      if (std::string_view(engine.name()) != "dynamics2d") {
        explain(engine, "swarmforage models ARGoS's dynamics2d engine only");
        continue;
      }
      use(engine);
      if (auto id = engine.attribute("id")) use(id);
      if (auto iterations = engine.attribute("iterations"))
        set_from("motion.physics_substeps", integer(engine, iterations), engine, iterations);
    }
  }

  // --- decisions that need the whole file -------------------------------------------------
  /// ARGoS stops at <experiment length> (0 = never), the loop functions at
  /// MaxSimTimeInSeconds (0 = never): the earlier one.
  void finish_run_time() {
    const std::optional<Timed>* limit = nullptr;
    for (const auto* candidate : {&length_, &max_sim_time_})
      if (*candidate && (*candidate)->value > 0.0 &&
          (!limit || (*candidate)->value < (*limit)->value))
        limit = candidate;
    if (!limit) return;
    const Timed& chosen = **limit;
    const std::optional<Timed>& other = limit == &length_ ? max_sim_time_ : length_;
    std::string source = path(chosen.node, chosen.attr);
    if (other) source += fmt::format(" (the earlier of it and {})", path(other->node, other->attr));
    set("run.max_time_s", chosen.value, source, origin(chosen.node, chosen.attr));
  }

  /// Robot count, then swarm.placement where ARGoS's grids put the robots exactly where one
  /// of swarmforage's placements does (or a uniform distribution over the arena = random).
  void finish_placement() {
    if (robots_sources_.empty() && !placed_one_by_one_) return;  // no foot-bots at all
    const std::string source =
        robots_sources_.size() == 1 && !placed_one_by_one_ ? robots_sources_.front()
        : placed_one_by_one_
            ? std::string(
                  "the foot-bots of /argos-configuration/arena (in <distribute> blocks "
                  "and placed one by one)")
            : fmt::format("the sum of {} foot-bot quantities", robots_sources_.size());
    const std::string where =
        first_quantity_ ? origin(first_quantity_->node, first_quantity_->attr)
                        : fmt::format("{}: {}", quote_input(source_), "/argos-configuration/arena");
    set("swarm.robots", robots_, source, where);

    for (const auto& block : blocks_) orientation(block);
    if (placed_one_by_one_) {
      unplaced("robots placed one by one as well");
      return;
    }
    if (blocks_.size() == 1 &&
        std::string_view(blocks_[0].position.attribute("method").value()) == "uniform") {
      uniform_placement(blocks_[0]);
      return;
    }
    std::vector<Vec3> starts;
    std::vector<double> spacings;
    for (const auto& block : blocks_) {
      if (std::string_view(block.position.attribute("method").value()) != "grid") {
        unplaced("several blocks that are not all grids");
        return;
      }
      if (!grid_starts(block, starts, spacings)) return;
    }
    for (const double spacing : spacings)
      for (const Placement placement : {Placement::kNest, Placement::kPaperGrid})
        if (matches(starts, placement, spacing)) {
          const std::string name(kPlacementNames[static_cast<std::size_t>(placement)]);
          const std::string grids = blocks_.size() == 1
                                        ? path(blocks_[0].position)
                                        : fmt::format("the {} grids", blocks_.size());
          const std::string at =
              fmt::format("{}: {}", quote_input(source_), path(blocks_[0].position));
          set("swarm.placement", name, grids + fmt::format(" (every robot where {} puts it)", name),
              at);
          set("swarm.spacing_m", spacing, grids + "@distances", at);
          for (const auto& block : blocks_) {
            use(block.position);
            for (const char* attr : {"method", "center", "distances", "layout"})
              if (auto a = block.position.attribute(attr)) use(a);
          }
          return;
        }
    unplaced("grids that are neither swarmforage's nest grid nor its paper grid");
  }

  /// ARGoS's grid: slot i of layout (cols, rows, layers) at centre + ((cols-1)/2 - i % cols,
  /// (rows-1)/2 - i / cols % rows) * distances (space.cpp, GridGenerator).
  bool grid_starts(const FootbotBlock& block, std::vector<Vec3>& starts,
                   std::vector<double>& spacings) {
    const pugi::xml_node p = block.position;
    const auto center = p.attribute("center"), distances = p.attribute("distances"),
               layout = p.attribute("layout");
    if (!center || !distances || !layout) {
      unplaced("a grid without center, distances or layout");
      return false;
    }
    const Vec3 c = vector3(p, center), d = vector3(p, distances);
    const auto l = reals(p, layout, 3);
    for (const double v : l)
      if (v < 1.0 || v != std::floor(v) || v > 1e6) fail(p, layout, "three whole numbers >= 1");
    const auto cols = static_cast<std::int64_t>(l[0]), rows = static_cast<std::int64_t>(l[1]),
               layers = static_cast<std::int64_t>(l[2]);
    if (block.quantity > cols * rows * layers)
      fail(p, layout, fmt::format("room for the {} robots of the block", block.quantity));
    if (layers > 1 && block.quantity > cols * rows) {
      unplaced("a grid of several layers");
      return false;
    }
    for (std::int64_t i = 0; i < block.quantity; ++i)
      starts.push_back(
          {c.x + (0.5 * static_cast<double>(cols - 1) - static_cast<double>(i % cols)) * d.x,
           c.y + (0.5 * static_cast<double>(rows - 1) - static_cast<double>(i / cols % rows)) * d.y,
           c.z});
    for (const double spacing : {d.x, d.y})
      if (spacing > 0.0 && std::find(spacings.begin(), spacings.end(), spacing) == spacings.end())
        spacings.push_back(spacing);
    return true;
  }

  bool matches(const std::vector<Vec3>& starts, Placement placement, double spacing_m) const {
    ArenaParams arena = config_.arena;
    Rng unused(0, StreamPurpose::kPlacement, 0);  // the grids draw nothing
    if (start_placement_problem(static_cast<std::int64_t>(starts.size()), placement, spacing_m,
                                arena))
      return false;
    const auto poses =
        start_poses(static_cast<std::int64_t>(starts.size()), placement, spacing_m, arena, unused);
    for (std::size_t i = 0; i < poses.size(); ++i)
      if (!near(poses[i].position.x, starts[i].x) || !near(poses[i].position.y, starts[i].y))
        return false;
    return true;
  }

  void uniform_placement(const FootbotBlock& block) {
    const pugi::xml_node p = block.position;
    const auto min = p.attribute("min"), max = p.attribute("max");
    if (!min || !max || arena_size_m_ <= 0.0) {
      unplaced("a uniform range without min and max, or in an arena that is not imported");
      return;
    }
    const Vec3 lo = vector3(p, min), hi = vector3(p, max);
    // swarmforage's random placement covers the arena, robot centres a body radius inside.
    const double half = 0.5 * arena_size_m_, slack = kRobotRadius_m + kPositionTolerance_m;
    const auto edge = [&](double v, double at) { return std::abs(v - at) <= slack; };
    if (!(edge(lo.x, -half) && edge(lo.y, -half) && edge(hi.x, half) && edge(hi.y, half))) {
      unplaced(
          "a uniform range smaller than the arena: swarmforage's random placement covers "
          "the whole arena");
      return;
    }
    use(p);
    for (auto attr : {p.attribute("method"), min, max}) use(attr);
    set("swarm.placement", std::string("random"), path(p) + " (uniform over the arena)",
        fmt::format("{}: {}", quote_input(source_), path(p)));
  }

  void orientation(const FootbotBlock& block) {
    const pugi::xml_node o = block.orientation;
    if (!o) return;
    const std::string_view method = o.attribute("method").value();
    if (method == "constant") {
      if (auto values = o.attribute("values")) {
        const Vec3 v = vector3(o, values);
        if (near(v.x, 0.0) && near(v.y, 0.0) && near(v.z, 0.0)) {
          use(o);
          use(o.attribute("method"));
          use(values);
          return;
        }
      }
    }
    explain(o, "swarmforage starts every robot at heading 0");
  }

  void unplaced(std::string_view why) {
    for (const auto& block : blocks_)
      if (block.position)
        explain(block.position,
                fmt::format("robot starts swarmforage cannot place ({}): swarm.placement keeps "
                            "its default",
                            why));
  }

  /// The authors' MaxClusterRadius is tau in metres; swarmforage's tau is a fraction of the
  /// arena area (tau = fraction x area).
  void finish_arpc_tau() {
    if (!max_cluster_radius_) return;
    const auto& [node, attr, radius_m] = *max_cluster_radius_;
    if (arena_size_m_ <= 0.0) {
      explain(attr,
              "arpc.tau_area_fraction is a fraction of the arena area, and the arena "
              "size was not imported");
      return;
    }
    const double area_m2 = arena_size_m_ * arena_size_m_;
    set("arpc.tau_area_fraction", radius_m / area_m2,
        fmt::format("{} / {} m^2 arena area", path(node, attr), format_real(area_m2)),
        origin(node, attr));
  }

  // --- the list of what is not mapped -----------------------------------------------------
  void list_unexplained(pugi::xml_node node) {
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      if (auto reason = reasons_.find(child.internal_object()); reason != reasons_.end()) {
        note(path(child), reason->second);
        continue;
      }
      if (!used(child.internal_object())) {
        note(path(child), kNotUnderstood);
        continue;
      }
      for (pugi::xml_attribute attr : child.attributes()) {
        if (auto reason = reasons_.find(attr.internal_object()); reason != reasons_.end())
          note(path(child, attr), reason->second);
        else if (!used(attr.internal_object()))
          note(path(child, attr), kNotUnderstood);
      }
      list_unexplained(child);
    }
  }
  void note(const std::string& what, std::string_view reason) {
    result_.unmapped.push_back(fmt::format("{} ({})", one_line(what), reason));
  }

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

std::string toml_comment(std::string_view text) { return one_line(text); }

}  // namespace

std::string_view dialect_name(ArgosDialect dialect) {
  switch (dialect) {
    case ArgosDialect::kCpfa:
      return "CPFA-ARGoS";
    case ArgosDialect::kArpcAuthors:
      return "the ARPC authors' code (Cluster-CPFA)";
    case ArgosDialect::kUnknown:
      break;
  }
  return "unknown loop functions";
}

ArgosImport import_argos_text(std::string_view xml_text, std::string_view source_name) {
  pugi::xml_document document;
  const pugi::xml_parse_result parsed =
      document.load_buffer(xml_text.data(), xml_text.size(), pugi::parse_default);
  if (!parsed) {
    const auto [line, column] = line_column(xml_text, parsed.offset);
    throw ConfigError(fmt::format("{}:{}:{}: XML syntax error: {}", quote_input(source_name), line,
                                  column, parsed.description()));
  }
  const pugi::xml_node root = document.document_element();
  if (std::string_view(root.name()) != kRoot)
    throw ConfigError(
        fmt::format("{}: not an ARGoS experiment file: the root element is <{}>, "
                    "expected <{}>",
                    quote_input(source_name), quote_input(root.name()), kRoot));
  ArgosImport imported = Importer(source_name).run(root);
  imported.source_name = std::string(source_name);
  validate_config(imported.config, quote_input(source_name));
  // The output must resolve to exactly this configuration when swarmforage reads it back.
  const SimConfig reread = parse_config_text(imported_toml(imported), "the imported TOML");
  if (config_hash(reread) != config_hash(imported.config))
    throw std::logic_error(
        "import-argos: the TOML it wrote does not read back to the same "
        "configuration");
  return imported;
}

ArgosImport import_argos_file(const std::string& path) {
  return import_argos_text(read_input_file(path, "ARGoS file"), path);
}

std::string imported_toml(const ArgosImport& imported) {
  std::string out = fmt::format(
      "# swarmforage experiment imported by `swarmforage import-argos` from\n"
      "#   {}\n"
      "# ({}). Each key names the ARGoS attribute it comes from;\n"
      "# every other key keeps swarmforage's default. What could not be mapped was listed on\n"
      "# stderr (docs/import-argos.md).\n",
      toml_comment(imported.source_name), dialect_name(imported.dialect));
  std::map<std::string, const ImportedKey*> by_key;
  for (const auto& key : imported.keys) by_key[key.key] = &key;
  std::string section;
  for (const auto& entry : config_entries(imported.config)) {
    const auto key = by_key.find(entry.key);
    if (key == by_key.end()) continue;
    const auto dot = entry.key.find('.');
    const std::string this_section = entry.key.substr(0, dot);
    if (this_section != section) {
      section = this_section;
      out += fmt::format("\n[{}]\n", section);
    }
    out += fmt::format("{} = {}  # {}\n", entry.key.substr(dot + 1), key->second->text,
                       toml_comment(key->second->source));
  }
  return out;
}

}  // namespace sf
