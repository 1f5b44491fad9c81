// Frame rendering with cairo: PNG/SVG files, and the colours the paper's Fig. 2 uses.
#include "viewer/frame_renderer.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "controllers/arpc/arpc_nest.h"
#include "viewer/recorder.h"

namespace sf {
namespace {

constexpr int kSize = 400;

/// One recorded sample of a hand-built scene with ARPC's layers in a 10 x 10 m arena.
struct Scene {
  std::vector<std::uint8_t> bytes;
  Scene() {
    SceneInfo info{10.0,
                   0.25,
                   0.085,
                   16.0,
                   "arpc",
                   {"departing", "searching"},
                   {kArpcLayers.begin(), kArpcLayers.end()},
                   {{-3, -3}, {4, -4}}};
    Snapshot s;
    s.tick = 160;
    s.robots = {{{-2, 3}, 0.0, 1, true, true, {1, 1}}, {{3, -2}, 1.0, 0, false, false, {}}};
    s.layers.resize(kArpcLayers.size());
    s.layers[kArpcRepulsive].points = {{{-4, 4}}, {{-4.2, 4}}};
    s.layers[kArpcSingletons].points = {{{-4, -1}}};
    s.layers[kArpcClusters].circles = {{1, {2, 2}, 1.0, 7}};
    s.layers[kArpcMembers].points = {{{2.3, 2.1}}, {{1.8, 1.7}}};
    s.layers[kArpcPheromones].points = {{{4, 4}, 0.8}};
    Recorder rec(8);
    rec.on_start(info);
    rec.on_sample(s);
    rec.finish(std::vector<ResourceEvent>{{5.0, EventKind::kPickup, 1, 1, {4, -4}},
                                          {9.0, EventKind::kDelivery, 1, 1, {0, 0}}});
    bytes = rec.bytes();
  }
};

struct Rendered {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface{nullptr,
                                                                             cairo_surface_destroy};
  Rgb at(double x_m, double y_m, const RecScene& scene) const {
    const double margin = std::round(kSize * 0.02),
                 scale = (kSize - 2 * margin) / scene.arena_size_m;
    const int px = static_cast<int>(margin + (x_m + 5) * scale),
              py = static_cast<int>(margin + (5 - y_m) * scale);
    cairo_surface_flush(surface.get());
    const unsigned char* row = cairo_image_surface_get_data(surface.get()) +
                               py * cairo_image_surface_get_stride(surface.get());
    const auto* pixel =
        reinterpret_cast<const std::uint32_t*>(row) + px;  // premultiplied ARGB, opaque here
    return {((*pixel >> 16) & 255) / 255.0, ((*pixel >> 8) & 255) / 255.0, (*pixel & 255) / 255.0};
  }
};

Rendered render(const Scene& scene, const HiddenLayers& hidden, int selected = -1) {
  RecordingReader reader(scene.bytes);
  RecSample state;
  EXPECT_TRUE(reader.next(state));
  TrailHistory trails(trail_samples(reader.scene()));
  trails.push(state);
  Rendered out;
  out.surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kSize, kSize));
  cairo_t* cr = cairo_create(out.surface.get());
  draw_frame(cr, FrameInput{reader.scene(), state, trails, reader.events(), hidden, selected},
             kSize);
  cairo_destroy(cr);
  return out;
}

double color_distance(Rgb a, Rgb b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::uint32_t big_endian_u32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

TEST(FrameRenderer, UsesTheFigureColours) {
  const Scene scene;
  const RecScene header = RecordingReader(scene.bytes).scene();
  const Rendered all = render(scene, {});
  // Cluster member point: green; repulsive point: yellow; remaining resource: near black.
  EXPECT_LT(color_distance(all.at(2.3, 2.1, header), parse_hex("#1d9a36")), 0.15);
  EXPECT_LT(color_distance(all.at(-4, 4, header), parse_hex("#f2c200")), 0.15);
  EXPECT_LT(color_distance(all.at(-3, -3, header), parse_hex(color_hex("resource"))), 0.15);
  // Inside the cluster disc (away from its points and label) the floor is tinted magenta.
  const Rgb inside = all.at(2.0, 1.3, header), floor = parse_hex(color_hex("floor"));
  EXPECT_GT(color_distance(inside, floor), 0.05);
  EXPECT_LT(inside.g, floor.g);  // magenta = less green
  // Carrying robot: black mark at its centre.
  EXPECT_LT(color_distance(all.at(-2, 3, header), parse_hex(color_hex("carry"))), 0.15);
}

TEST(FrameRenderer, HidingALayerRemovesIt) {
  const Scene scene;
  const RecScene header = RecordingReader(scene.bytes).scene();
  const std::vector<std::string_view> known = {"clusters", "members"};
  HiddenLayers layers;
  layers.hide("clusters,members", known);
  const Rendered hidden = render(scene, layers);
  EXPECT_LT(color_distance(hidden.at(2.0, 1.3, header), parse_hex(color_hex("floor"))), 0.02);
  EXPECT_LT(color_distance(hidden.at(2.3, 2.1, header), parse_hex(color_hex("floor"))), 0.02);
  EXPECT_THROW(layers.hide("clusters,nope", known), std::invalid_argument);
  EXPECT_NO_THROW(layers.hide("trails,robots", known));  // the viewer's own
}

TEST(FrameRenderer, WritesValidPngAndSvg) {
  const Scene scene;
  RecordingReader reader(scene.bytes);
  RecSample state;
  ASSERT_TRUE(reader.next(state));
  TrailHistory trails(4);
  trails.push(state);
  const FrameInput input{reader.scene(), state, trails, reader.events(), {}, 0};
  const auto dir = std::filesystem::path(testing::TempDir()) / "sf_frame_test";
  std::filesystem::create_directories(dir);
  write_frame_png((dir / "f.png").string(), input, 321);
  write_frame_svg((dir / "f.svg").string(), input, 321);
  const std::string png = read_file(dir / "f.png");
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian_u32(png, 16), 321u);
  EXPECT_EQ(big_endian_u32(png, 20), 321u);
  const std::string svg = read_file(dir / "f.svg");
  const std::size_t root = svg.find("<svg");
  ASSERT_NE(root, std::string::npos);
  const std::string root_tag = svg.substr(root, svg.find('>', root) - root);
  EXPECT_NE(root_tag.find("width=\"321px\""), std::string::npos) << root_tag;
  EXPECT_NE(root_tag.find("height=\"321px\""), std::string::npos) << root_tag;
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_THROW(write_frame_png((dir / "missing" / "f.png").string(), input, 64),
               std::runtime_error);
}

TEST(FrameRenderer, LabelsAndScaleBar) {
  EXPECT_EQ(minutes_label(15), "0.25 min");
  EXPECT_EQ(minutes_label(120), "2 min");
  EXPECT_EQ(minutes_label(975), "16.25 min");
  EXPECT_EQ(minutes_label(600), "10 min");
  EXPECT_EQ(minutes_label(0), "0 min");
  EXPECT_DOUBLE_EQ(scale_bar_length_m(10), 2.0);
  EXPECT_DOUBLE_EQ(scale_bar_length_m(14), 2.0);
  EXPECT_DOUBLE_EQ(scale_bar_length_m(4), 0.5);
  EXPECT_DOUBLE_EQ(scale_bar_length_m(100), 20.0);
}

TEST(FrameRenderer, TrailHistoryKeepsTheLastSamples) {
  TrailHistory trails(2);
  RecSample s;
  s.robots.resize(1);
  for (int i = 0; i < 5; ++i) {
    s.robots[0].position = {i, 0};
    trails.push(s);
  }
  EXPECT_EQ(trails.trail(0), (std::vector<QPoint>{{2, 0}, {3, 0}, {4, 0}}));
  EXPECT_TRUE(trails.trail(3).empty());
}

}  // namespace
}  // namespace sf
