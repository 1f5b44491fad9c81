#include "config/layout_input.h"

#include <fmt/format.h>
#include <png.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>

#include "config/config.h"
#include "config/file_io.h"
#include "core/sha256.h"

namespace sf {
namespace {

/// What identifies a file's content without reading it (a change of either re-reads it).
struct FileStamp {
  std::uintmax_t size = 0;
  std::filesystem::file_time_type modified{};
  bool operator==(const FileStamp&) const = default;
};

/// nullopt if the file cannot be stat'ed (read_input_file then reports why).
std::optional<FileStamp> stamp_of(const std::string& path) {
  std::error_code ec;
  FileStamp stamp;
  stamp.size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  stamp.modified = std::filesystem::last_write_time(path, ec);
  if (ec) return std::nullopt;
  return stamp;
}

/// A per-process cache of loads, one per loader type; safe to call from sweep threads.
template <class Loaded>
class LoadCache {
 public:
  template <class Load>
  Loaded get(const std::string& path, Load&& load) {
    const auto stamp = stamp_of(path);
    {
      std::lock_guard lock(mutex_);
      const auto it = entries_.find(path);
      if (stamp && it != entries_.end() && it->second.first == *stamp) return it->second.second;
    }
    Loaded loaded = load();  // throws ConfigError: nothing cached
    if (stamp) {
      std::lock_guard lock(mutex_);
      entries_[path] = {*stamp, loaded};
    }
    return loaded;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::pair<FileStamp, Loaded>> entries_;
};

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

/// A whole field as a double (from_chars: no locale, no leading '+'); nullopt otherwise.
std::optional<double> parse_number(std::string_view field) {
  field = trim(field);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size()) return std::nullopt;
  return value;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

bool is_header(const std::vector<std::string_view>& fields) {
  return fields.size() == 2 &&
         ((fields[0] == "x_m" && fields[1] == "y_m") || (fields[0] == "x" && fields[1] == "y"));
}

LayoutPoints parse_layout_csv(std::string_view text, const std::string& path) {
  LayoutPoints points;
  bool header_seen = false;
  std::int64_t line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto newline = text.find('\n', start);
    std::string_view line = text.substr(start, newline - start);
    start = newline == std::string_view::npos ? text.size() + 1 : newline + 1;
    ++line_number;
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const std::string where = fmt::format("{}:{}", quote_input(path), line_number);
    const std::vector<std::string_view> fields = split_commas(line);
    if (!header_seen) {
      if (!is_header(fields))
        throw ConfigError(fmt::format("{}: expected the header x_m,y_m (or x,y), got \"{}\"", where,
                                      quote_input(line)));
      header_seen = true;
      continue;
    }
    if (fields.size() != 2)
      throw ConfigError(fmt::format("{}: expected 2 columns x_m,y_m, got {} (\"{}\")", where,
                                    fields.size(), quote_input(line)));
    const auto x = parse_number(fields[0]);
    const auto y = parse_number(fields[1]);
    if (!x || !y)
      throw ConfigError(
          fmt::format("{}: expected two numbers x_m,y_m, got \"{}\"", where, quote_input(line)));
    if (!std::isfinite(*x) || !std::isfinite(*y))
      throw ConfigError(fmt::format("{}: expected two finite numbers x_m,y_m, got \"{}\"", where,
                                    quote_input(line)));
    points.positions.push_back({*x == 0.0 ? 0.0 : *x, *y == 0.0 ? 0.0 : *y});
    points.lines.push_back(line_number);
  }
  if (points.positions.empty())
    throw ConfigError(
        fmt::format("{}: no positions: expected the header x_m,y_m and one row x,y per resource",
                    quote_input(path)));
  return points;
}

DensityMask decode_mask(std::string_view bytes, const std::string& path) {
  const std::string where = quote_input(path);
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw ConfigError(fmt::format("{}: not a PNG file (expected the PNG signature)", where));
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw ConfigError(fmt::format("{}: unreadable PNG: {}", where, image.message));
  const auto pixels = static_cast<std::int64_t>(image.width) * image.height;
  if (pixels > kMaxMaskPixels) {
    png_image_free(&image);
    throw ConfigError(fmt::format("{}: a {}x{} mask: expected at most {} pixels", where,
                                  image.width, image.height, kMaxMaskPixels));
  }
  image.format = PNG_FORMAT_GA;
  std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr))
    throw ConfigError(fmt::format("{}: unreadable PNG: {}", where, image.message));
  DensityMask mask;
  mask.width = image.width;
  mask.height = image.height;
  mask.weights.resize(static_cast<std::size_t>(pixels));
  for (std::size_t i = 0; i < mask.weights.size(); ++i)
    mask.weights[i] = std::uint32_t{buffer[2 * i + 1]} * (255u - buffer[2 * i]);
  const std::uint64_t total =
      std::accumulate(mask.weights.begin(), mask.weights.end(), std::uint64_t{0});
  if (total == 0)
    throw ConfigError(
        fmt::format("{}: every pixel is white or transparent: expected some dark, opaque pixels "
                    "(weight = alpha x darkness)",
                    where));
  return mask;
}

}  // namespace

LoadedPoints load_layout_csv(const std::string& path) {
  static LoadCache<LoadedPoints> cache;
  return cache.get(path, [&] {
    const std::string text = read_input_file(path, "layout file");
    return LoadedPoints{std::make_shared<const LayoutPoints>(parse_layout_csv(text, path)),
                        sha256_hex(text)};
  });
}

LoadedMask load_density_mask(const std::string& path) {
  static LoadCache<LoadedMask> cache;
  return cache.get(path, [&] {
    const std::string bytes = read_input_file(path, "density mask");
    return LoadedMask{std::make_shared<const DensityMask>(decode_mask(bytes, path)),
                      sha256_hex(bytes)};
  });
}

}  // namespace sf
