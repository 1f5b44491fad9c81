#include "controllers/arpc/arpc_controller.h"

#include "controllers/cpfa/cpfa_controller.h"

namespace sf {

ArpcController::ArpcController(const ControllerContext& context, const CpfaParams& cpfa,
                               const ArpcParams& arpc)
    : settings_(resolve_arpc_settings(context, arpc)) {
  constants_.cpfa = make_cpfa_constants(context, cpfa);
  constants_.settings = &settings_;
  const std::vector<CpfaRobot> robots = make_cpfa_robots(context);
  robots_.reserve(robots.size());
  for (const CpfaRobot& c : robots) robots_.push_back(make_arpc_robot(c, settings_));
  radio_.reserve(static_cast<std::size_t>(context.robots));
}

void ArpcController::step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out) {
  const ArpcStep s{constants_, in, out, robot, &radio_};
  arpc_step(robots_[robot], s, nest);
}

void ArpcController::deliver_field_reports(Nest& nest) {
  for (const std::uint32_t robot : radio_) nest.report_spiral_exhausted(robot);
  radio_.clear();
}

void ArpcController::append_extras(Extras& extras) const {
  CpfaCounters cpfa;
  ArpcCounters arpc;
  for (const ArpcRobot& r : robots_) {
    cpfa += r.cpfa.counters;
    arpc += r.counters;
  }
  append_cpfa_counters(cpfa, extras);
  extras.emplace_back("repulsion_trips", arpc.repulsion_trips);
  extras.emplace_back("arpc_lost_resource_events", arpc.lost_resource_events);
  extras.emplace_back("arpc_lost_trips", arpc.lost_trips);
}

void ArpcController::fill_layers(Layers& layers) const {
  std::vector<LayerPoint>& points = layers[kArpcRepulsive].points;
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    const auto [first, second] = robots_[i].memory.chronological();
    const auto tag = static_cast<std::int32_t>(i);
    for (const Vec2 p : first) points.push_back({p, 1.0, tag});
    for (const Vec2 p : second) points.push_back({p, 1.0, tag});
  }
}

}  // namespace sf
