#pragma once
// The spiral an ARPC robot searches at a repulsion target: the shared square spiral (paper
// variant: "a spiral search ... with radius tau") or the authors' Archimedean spiral (point n
// at angle n * step, radius growth * angle, finished beyond tau).
#include <cstdint>

#include "core/vec2.h"
#include "motion/spiral.h"

namespace sf {

struct ArchimedeanSpiral {
  Vec2 centre;
  double step_rad = 0.3;
  double growth_m_per_rad = 0.01;
  double max_radius_m = 0.98;
  std::int64_t index = 0;

  double radius_m() const { return growth_m_per_rad * step_rad * static_cast<double>(index); }
  Vec2 waypoint() const;
  void advance() { ++index; }
  bool finished() const { return radius_m() > max_radius_m; }
};

struct ArpcSpiral {
  bool archimedean = false;
  SquareSpiral square;
  ArchimedeanSpiral arch;

  Vec2 waypoint() const { return archimedean ? arch.waypoint() : square.waypoint(); }
  bool finished() const { return archimedean ? arch.finished() : square.finished(); }
};

}  // namespace sf
