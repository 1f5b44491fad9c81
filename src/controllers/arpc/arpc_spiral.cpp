#include "controllers/arpc/arpc_spiral.h"

namespace sf {

Vec2 ArchimedeanSpiral::waypoint() const {
  const double angle_rad = step_rad * static_cast<double>(index);
  return centre + Vec2::from_polar(growth_m_per_rad * angle_rad, angle_rad);
}

}  // namespace sf
