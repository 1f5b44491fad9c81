#include "motion/contact_solver.h"

#include <algorithm>
#include <cmath>

namespace sf {

namespace {

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

Vec2 perpendicular(Vec2 v) { return {-v.y, v.x}; }

/// `v` cut to length `limit` (chipmunk's cpvclamp).
Vec2 clamp_length(Vec2 v, double limit) {
  const double length_sq = v.norm_sq();
  return length_sq > limit * limit ? v * (limit / std::sqrt(length_sq)) : v;
}

}  // namespace

void ContactSolver::detect(std::span<const SolverBody> bodies) {
  const double touch_sq = 4.0 * p_.radius_m * p_.radius_m;
  for (auto& arbiter : arbiters_) {
    const Vec2 delta = bodies[arbiter.b].position - bodies[arbiter.a].position;
    const double d_sq = delta.norm_sq();
    const bool was_touching = arbiter.touching;
    arbiter.touching = d_sq < touch_sq;  // chipmunk's circle-circle test
    if (!arbiter.touching) continue;
    const double d = std::sqrt(d_sq);
    arbiter.normal = d > 0.0 ? delta / d : Vec2{1.0, 0.0};
    if (!was_touching) arbiter.normal_impulse = arbiter.tangent_impulse = 0.0;
  }
}

void ContactSolver::apply_impulse(std::span<SolverBody> bodies, Arbiter& arbiter,
                                  double normal_delta, double tangent_delta) const {
  const Vec2 impulse =
      arbiter.normal * normal_delta + perpendicular(arbiter.normal) * tangent_delta;
  bodies[arbiter.a].velocity -= impulse / p_.mass_kg;
  bodies[arbiter.b].velocity += impulse / p_.mass_kg;
}

bool ContactSolver::solve_contact(std::span<SolverBody> bodies, Arbiter& arbiter) const {
  const SolverBody& a = bodies[arbiter.a];
  const SolverBody& b = bodies[arbiter.b];
  const Vec2 n = arbiter.normal, t = perpendicular(n);
  // Velocity of b's surface point relative to a's at the contact (a's at +R n, b's at -R n).
  const Vec2 relative = (b.velocity - t * (b.spin_rad_per_s * p_.radius_m)) -
                        (a.velocity + t * (a.spin_rad_per_s * p_.radius_m));
  const double normal_speed = relative.dot(n), tangent_speed = relative.dot(t);
  const double pair_mass = 0.5 * p_.mass_kg;  // both bodies' translation; rotation is held
  const double old_normal = arbiter.normal_impulse, old_tangent = arbiter.tangent_impulse;
  arbiter.normal_impulse = std::max(old_normal - normal_speed * pair_mass, 0.0);
  const double tangent_limit = p_.friction * arbiter.normal_impulse;
  arbiter.tangent_impulse =
      std::clamp(old_tangent - tangent_speed * pair_mass, -tangent_limit, tangent_limit);
  const double normal_delta = arbiter.normal_impulse - old_normal;
  const double tangent_delta = arbiter.tangent_impulse - old_tangent;
  apply_impulse(bodies, arbiter, normal_delta, tangent_delta);
  return normal_delta != 0.0 || tangent_delta != 0.0;
}

bool ContactSolver::solve_drive(SolverBody& body) const {
  const Vec2 old = body.drive_impulse;
  body.drive_impulse = clamp_length(old + (body.drive_velocity - body.velocity) * p_.mass_kg,
                                    p_.max_drive_impulse_ns);
  const Vec2 delta = body.drive_impulse - old;
  body.velocity += delta / p_.mass_kg;
  return delta.x != 0.0 || delta.y != 0.0;
}

void ContactSolver::solve(std::span<SolverBody> bodies, std::span<const Pair> pairs) {
  // Arbiters for the candidate pairs, with the impulses of contacts that persist.
  arbiters_.clear();
  for (const auto& [a, b] : pairs) {
    Arbiter arbiter;
    arbiter.a = a;
    arbiter.b = b;
    const std::uint64_t key = pair_key(bodies[a].robot, bodies[b].robot);
    const auto cached =
        std::lower_bound(touching_.begin(), touching_.end(), key,
                         [](const CachedContact& c, std::uint64_t k) { return c.key < k; });
    if (cached != touching_.end() && cached->key == key) {
      arbiter.touching = true;
      arbiter.normal_impulse = cached->normal_impulse;
      arbiter.tangent_impulse = cached->tangent_impulse;
    }
    arbiters_.push_back(arbiter);
  }
  for (int step = 0; step < p_.steps; ++step) {
    for (auto& body : bodies) body.position += body.velocity * p_.step_s;  // positions first
    detect(bodies);
    // Warm start: last step's impulses again (chipmunk's applyCachedImpulse, dt ratio 1).
    for (auto& arbiter : arbiters_)
      if (arbiter.touching)
        apply_impulse(bodies, arbiter, arbiter.normal_impulse, arbiter.tangent_impulse);
    for (auto& body : bodies) body.velocity += body.drive_impulse / p_.mass_kg;
    // Sequential impulses, a fixed number of sweeps as chipmunk's; a sweep that changes no
    // impulse leaves the state as it found it, so the sweeps after it would too: stop there
    // (the result is the same to the bit).
    for (int it = 0; it < p_.iterations; ++it) {
      bool changed = false;
      for (auto& arbiter : arbiters_)
        if (arbiter.touching) changed |= solve_contact(bodies, arbiter);
      for (auto& body : bodies) changed |= solve_drive(body);
      if (!changed) break;
    }
  }
  touching_.clear();
  for (const auto& arbiter : arbiters_)
    if (arbiter.touching)
      touching_.push_back({pair_key(bodies[arbiter.a].robot, bodies[arbiter.b].robot),
                           arbiter.normal_impulse, arbiter.tangent_impulse});
  std::sort(touching_.begin(), touching_.end(),
            [](const CachedContact& x, const CachedContact& y) { return x.key < y.key; });
}

}  // namespace sf
