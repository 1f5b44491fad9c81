// Importer: bookkeeping, and the framework, controller, loop-function and physics elements.
#include "argos_import/importer.h"

#include <fmt/format.h>

#include <map>

#include "config/file_io.h"
#include "core/rng.h"
#include "world/start_placement.h"
#include "world/world_params.h"

namespace sf::argos_detail {

ArgosImport Importer::run(const pugi::xml_node root) {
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

void Importer::explain(pugi::xml_node node, std::string reason) {
  reasons_[node.internal_object()] = std::move(reason);
}

void Importer::explain(pugi::xml_attribute attr, std::string reason) {
  reasons_[attr.internal_object()] = std::move(reason);
}

std::string Importer::path(pugi::xml_node node) {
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

std::string Importer::path(pugi::xml_node node, pugi::xml_attribute attr) {
  return fmt::format("{}@{}={}", path(node), attr.name(), std::string(trimmed(attr.value())));
}

std::string Importer::origin(pugi::xml_node node, pugi::xml_attribute attr) const {
  return fmt::format("{}: {}", quote_input(source_), quote_input(path(node, attr)));
}

void Importer::fail(pugi::xml_node node, pugi::xml_attribute attr,
                    std::string_view expected) const {
  throw ConfigError(fmt::format("{}: expected {}", origin(node, attr), expected));
}

double Importer::real(pugi::xml_node node, pugi::xml_attribute attr) const {
  if (auto value = parse_real(attr.value())) return *value;
  fail(node, attr, "a number");
}

std::int64_t Importer::integer(pugi::xml_node node, pugi::xml_attribute attr) const {
  if (auto value = parse_integer(attr.value())) return *value;
  fail(node, attr, "an integer");
}

std::vector<double> Importer::reals(pugi::xml_node node, pugi::xml_attribute attr,
                                    std::size_t size) const {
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

Vec3 Importer::vector3(pugi::xml_node node, pugi::xml_attribute attr) const {
  const auto v = reals(node, attr, 3);
  return {v[0], v[1], v[2]};
}

void Importer::set(std::string_view key, const ConfigValue& value, std::string source,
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

void Importer::set_from(std::string_view key, const ConfigValue& value, pugi::xml_node node,
                        pugi::xml_attribute attr, std::string_view note) {
  use(attr);
  std::string source = path(node, attr);
  if (!note.empty()) source += fmt::format(" ({})", note);
  set(key, value, std::move(source), origin(node, attr));
}

void Importer::set_real(std::string_view key, pugi::xml_node node, pugi::xml_attribute attr,
                        double scale, std::string_view note) {
  set_from(key, real(node, attr) * scale, node, attr, note);
}

void Importer::framework(pugi::xml_node node) {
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

void Importer::experiment(pugi::xml_node node) {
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

void Importer::controllers(pugi::xml_node node) {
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

void Importer::controller(pugi::xml_node node, bool arpc) {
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

void Importer::devices(pugi::xml_node node) {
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

void Importer::controller_settings(pugi::xml_node node, bool arpc) {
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

void Importer::loop_functions(pugi::xml_node node) {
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

void Importer::cpfa_parameters(pugi::xml_node node) {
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

void Importer::loop_settings(pugi::xml_node node) {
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
    } else if (name == "NumberOfClusters" || name == "ClusterWidthX" || name == "ClusterLengthY") {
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

void Importer::cluster_settings(pugi::xml_node node, pugi::xml_attribute clusters,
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

void Importer::physics_engines(pugi::xml_node node) {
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
}  // namespace sf::argos_detail
