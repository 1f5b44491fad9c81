#pragma once
// The files a `file` resource layout names, read here (the world floor reads no file): a CSV
// of positions and a PNG density mask, each read through read_input_file (regular file, size
// cap), parsed, and returned as plain data with the SHA-256 of the bytes read. Loads are
// cached by (absolute path, size, modification time), so the configurations of a sweep share
// one immutable copy and a file is decoded once per process unless it changes.
#include <memory>
#include <string>

#include "world/world_params.h"

namespace sf {

/// Largest density mask accepted, in pixels (a 1 MiB PNG can inflate to gigabytes).
inline constexpr std::int64_t kMaxMaskPixels = 4096 * 4096;

struct LoadedPoints {
  std::shared_ptr<const LayoutPoints> points;
  std::string sha256;
};
struct LoadedMask {
  std::shared_ptr<const DensityMask> mask;
  std::string sha256;
};

/// A CSV with the header `x_m,y_m` (or `x,y`), then one `x,y` row of finite numbers per
/// resource; `#` starts a comment, blank lines are skipped. Throws ConfigError
/// "PATH:LINE: ... expected ..." (or "PATH: ..." for an unreadable or empty file).
LoadedPoints load_layout_csv(const std::string& path);
/// A PNG of any colour type and depth, decoded to gray + alpha; weight = alpha x (255 - gray).
/// Throws ConfigError "PATH: ..." for an unreadable file, a file that is not a PNG, a mask of
/// more than kMaxMaskPixels pixels or one whose every pixel is white or transparent.
LoadedMask load_density_mask(const std::string& path);

}  // namespace sf
