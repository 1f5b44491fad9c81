#pragma once
// Constant world parameters: arena, nest, resources, robot body. Frozen after load.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/fields.h"
#include "core/vec2.h"

namespace sf {

/// Foot-bot geometry (ARGoS footbot_entity.cpp) and the CPFA nest; fixed by the reference.
/// ARGoS's foot-bot BODY_RADIUS, a float literal (0.085036758f) as ARGoS stores it: ray casts
/// and contacts then round as ARGoS's do.
inline constexpr double kRobotRadius_m = static_cast<double>(0.085036758f);
/// ARGoS FOOTBOT_INTERWHEEL_DISTANCE, also a float literal (0.14f).
inline constexpr double kWheelBase_m = static_cast<double>(0.14f);
inline constexpr double kNestRadius_m = 0.25;
/// CPFA keeps targets this far inside the arena edge (arena/2 - body radius).
inline constexpr double kForageMargin_m = 0.085;

struct ArenaParams {
  double size_m = 14.0;  ///< side of the square arena centred at the origin, m

  void visit_fields(FieldVisitor& v) {
    v.real("size_m", size_m, {0.5, 1000.0, true}, "m",
           "side of the square arena, centred at (0,0)");
  }
  double half_m() const { return 0.5 * size_m; }
  /// Half side of the rectangle robots may target (CPFA's forage range).
  double forage_half_m() const { return half_m() - kForageMargin_m; }
};

enum class Distribution { kRandom, kClustered, kPowerlaw, kFile };
inline constexpr std::array<std::string_view, 4> kDistributionNames = {"random", "clustered",
                                                                       "powerlaw", "file"};

/// Positions read from a layout CSV (by the configuration layer: this floor reads no file).
struct LayoutPoints {
  std::vector<Vec2> positions;      ///< in file order
  std::vector<std::int64_t> lines;  ///< the file line of each position, for messages
};

/// A density mask decoded from a PNG (by the configuration layer): row 0 is the image's top
/// row (largest y), weight = alpha x darkness, 0..255*255.
struct DensityMask {
  std::int64_t width = 0;
  std::int64_t height = 0;
  std::vector<std::uint32_t> weights;  ///< width * height, row by row
};

struct ResourceParams {
  std::int64_t count = 48;  ///< number of resources
  Distribution distribution = Distribution::kRandom;
  std::int64_t cluster_side = 0;   ///< clustered: cells per side; 0 = paper rule (4, N/16 clusters)
  std::int64_t cluster_count = 0;  ///< clustered: number of clusters; 0 = derived from count
  double item_radius_m =
      0.05;                  ///< FoodRadius: grid = 3r, separation = 2r, nest clearance = nest + r
  std::string file;          ///< file: CSV of positions (absolute once loaded); "" = none
  std::string file_sha256;   ///< derived: SHA-256 of the CSV's content
  std::string density_mask;  ///< file: PNG density mask (absolute once loaded); "" = none
  std::string density_mask_sha256;  ///< derived: SHA-256 of the PNG's content
  /// The content of `file` and `density_mask`, loaded with them (shared: immutable, so
  /// copies of a configuration in a sweep share one load). Not keys: the digests stand for them.
  std::shared_ptr<const LayoutPoints> file_points;
  std::shared_ptr<const DensityMask> mask;

  void visit_fields(FieldVisitor& v) {
    v.integer("count", count, {1, 1'000'000}, "number of resources");
    visit_enum(v, "distribution", distribution, kDistributionNames,
               "resource layout: random, clustered or powerlaw (CPFA-ARGoS generators), or file "
               "(positions from resources.file, or drawn from resources.density_mask)");
    v.integer("cluster_side", cluster_side, {0, 1000},
              "clustered: items per cluster side; 0 = 4 (the ARPC experiments' 4x4 blocks)");
    v.integer("cluster_count", cluster_count, {0, 100'000},
              "clustered: number of clusters; 0 = ceil(count / side^2)");
    v.real("item_radius_m", item_radius_m, {0.001, 1.0, true}, "m",
           "resource radius r: placement grid 3r, separation 2r (CPFA FoodRadius)");
    v.text("file", file, TextKind::kPath,
           "distribution file: CSV of positions (header x_m,y_m), one row per resource");
    v.text("file_sha256", file_sha256, TextKind::kDerived,
           "derived: SHA-256 of resources.file's content");
    v.text("density_mask", density_mask, TextKind::kPath,
           "distribution file: PNG; count items drawn with probability ~ alpha x darkness");
    v.text("density_mask_sha256", density_mask_sha256, TextKind::kDerived,
           "derived: SHA-256 of resources.density_mask's content");
  }
};

}  // namespace sf
