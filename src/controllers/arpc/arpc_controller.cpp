#include "controllers/arpc/arpc_controller.h"

#include "controllers/cpfa/cpfa_controller.h"

namespace sf {

ArpcController::ArpcController(const SimConfig& config, std::int64_t robots)
    : settings_(resolve_arpc_settings(config)) {
  constants_.cpfa = make_cpfa_constants(config);
  constants_.settings = &settings_;
  std::vector<CpfaRobot> cpfa = make_cpfa_robots(config, robots);
  robots_.reserve(cpfa.size());
  for (const CpfaRobot& c : cpfa) robots_.push_back(make_arpc_robot(c, settings_));
  radio_.reserve(static_cast<std::size_t>(robots));
}

void ArpcController::step(std::uint32_t robot, const Perception& in, Nest* nest, Command& out) {
  const ArpcStep s{constants_, in, out, robot, &radio_};
  arpc_step(robots_[robot], s, nest);
}

void ArpcController::deliver_field_reports(Nest& nest) {
  for (const std::uint32_t robot : radio_) nest.report_spiral_exhausted(robot);
  radio_.clear();
}

void ArpcController::append_extras(std::vector<std::pair<std::string, double>>& extras) const {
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

void ArpcController::fill_snapshot(Snapshot& snapshot) const {
  for (std::uint32_t i = 0; i < robots_.size(); ++i) {
    const auto [first, second] = robots_[i].memory.chronological();
    for (const Vec2 p : first)
      snapshot.repulsive_points.push_back({static_cast<std::int32_t>(i), p});
    for (const Vec2 p : second)
      snapshot.repulsive_points.push_back({static_cast<std::int32_t>(i), p});
  }
}

}  // namespace sf
