#pragma once
// Robot failures (docs/failures.md): when each robot stops for good, drawn once at the start
// of a run. Off by default (rate 0, nothing scheduled), and then nothing is drawn.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/fields.h"

namespace sf {

/// What becomes of the resource a robot carries when it fails.
enum class CarriedOnFailure { kDrop, kLose };
inline constexpr std::array<std::string_view, 2> kCarriedOnFailureNames = {"drop", "lose"};

struct FailureParams {
  /// Exponential failures: each robot's failure time is drawn once from its own stream.
  double rate_per_hour = 0.0;
  /// Scheduled failures: this many robots, chosen uniformly without replacement, fail at
  /// scheduled_at_s (a robot with an earlier random failure time keeps the earlier one).
  std::int64_t scheduled_robots = 0;
  double scheduled_at_s = 0.0;
  CarriedOnFailure carried = CarriedOnFailure::kDrop;

  void visit_fields(FieldVisitor& v) {
    v.real("rate_per_hour", rate_per_hour, {0.0, 1.0e6}, "1/h",
           "failures per robot per hour (exponential; 0: no random failures)");
    v.integer("scheduled_robots", scheduled_robots, {0, 100'000},
              "robots (chosen at random) that fail at scheduled_at_s (0: none)");
    v.real("scheduled_at_s", scheduled_at_s, {0.0, 1.0e7}, "s",
           "time at which the scheduled_robots fail");
    visit_enum(v, "carried", carried, kCarriedOnFailureNames,
               "a failed robot's resource: drop (back on the floor in front of it) or lose "
               "(removed from the run)");
  }
  bool enabled() const { return rate_per_hour > 0.0 || scheduled_robots > 0; }
};

/// A problem of `params` against the swarm size, naming the keys, or nothing.
std::optional<std::string> failure_problem(const FailureParams& params, std::int64_t robots);

inline constexpr double kNeverFails_s = std::numeric_limits<double>::infinity();

/// Each robot's failure time (index = robot id; kNeverFails_s if it never fails), from
/// Rng(seed, kFailure, robot id) for the exponential draw and Rng(seed, kFailure,
/// kFailureScheduleStream) for the choice of the scheduled robots. Empty if disabled.
std::vector<double> failure_times_s(const FailureParams& params, std::int64_t robots,
                                    std::uint64_t seed);

/// The failure stream's index that chooses the scheduled robots (above every robot id).
inline constexpr std::uint64_t kFailureScheduleStream = std::uint64_t{1} << 32;

}  // namespace sf
