// Importer: the arena's robots, and the decisions that need the whole file (run time,
// placement, ARPC's tau) and the list of what is not mapped.
#include <fmt/format.h>

#include <map>

#include "argos_import/importer.h"
#include "config/file_io.h"
#include "core/rng.h"
#include "world/start_placement.h"
#include "world/world_params.h"

namespace sf::argos_detail {

void Importer::arena(pugi::xml_node node) {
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

void Importer::distribute(pugi::xml_node node) {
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

void Importer::finish_run_time() {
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

void Importer::finish_placement() {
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
        const std::string grids = blocks_.size() == 1 ? path(blocks_[0].position)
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

bool Importer::grid_starts(const FootbotBlock& block, std::vector<Vec3>& starts,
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

bool Importer::matches(const std::vector<Vec3>& starts, Placement placement,
                       double spacing_m) const {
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

void Importer::uniform_placement(const FootbotBlock& block) {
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

void Importer::orientation(const FootbotBlock& block) {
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

void Importer::unplaced(std::string_view why) {
  for (const auto& block : blocks_)
    if (block.position)
      explain(block.position,
              fmt::format("robot starts swarmforage cannot place ({}): swarm.placement keeps "
                          "its default",
                          why));
}

void Importer::finish_arpc_tau() {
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

void Importer::list_unexplained(pugi::xml_node node) {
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

void Importer::note(const std::string& what, std::string_view reason) {
  result_.unmapped.push_back(fmt::format("{} ({})", one_line(what), reason));
}
}  // namespace sf::argos_detail
