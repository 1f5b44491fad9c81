#include "viewer/replay_html.h"

#include <array>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "viewer/style.h"
#include "viewer_assets/replay_decoder_js.h"
#include "viewer_assets/replay_draw_js.h"
#include "viewer_assets/replay_player_js.h"
#include "viewer_assets/replay_template_html.h"

namespace sf {
namespace {

std::string html_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// Inline scripts must not contain a closing script tag.
std::string_view checked_script(std::string_view js) {
  if (js.find("</script") != std::string_view::npos) {
    throw std::logic_error("embedded viewer script contains </script");
  }
  return js;
}

/// Replaces every placeholder occurrence in one pass (inserted text is not rescanned).
std::string fill_template(std::string_view page,
                          std::span<const std::pair<std::string_view, std::string_view>> fills) {
  std::string out;
  std::size_t done = 0;
  while (true) {
    std::size_t best = std::string_view::npos, which = 0;
    for (std::size_t i = 0; i < fills.size(); ++i) {
      const std::size_t at = page.find(fills[i].first, done);
      if (at < best) best = at, which = i;
    }
    if (best == std::string_view::npos) break;
    out.append(page.substr(done, best - done));
    out.append(fills[which].second);
    done = best + fills[which].first.size();
  }
  out.append(page.substr(done));
  return out;
}

}  // namespace

std::string base64_encode(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    for (int shift : {18, 12, 6, 0}) out += kAlphabet[(v >> shift) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = (bytes[i] << 16) | (rest == 2 ? bytes[i + 1] << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string build_replay_html(std::span<const std::uint8_t> recording, std::string_view title) {
  const std::string escaped_title = html_escape(title);
  const std::string style = style_json();
  const std::string data = base64_encode(recording);
  const std::array<std::pair<std::string_view, std::string_view>, 6> fills = {{
      {"{{SF_TITLE}}", escaped_title},
      {"{{SF_STYLE_JSON}}", style},
      {"{{SF_DATA_BASE64}}", data},
      {"{{SF_DECODER_JS}}", checked_script(embedded::kReplayDecoderJs)},
      {"{{SF_DRAW_JS}}", checked_script(embedded::kReplayDrawJs)},
      {"{{SF_PLAYER_JS}}", checked_script(embedded::kReplayPlayerJs)},
  }};
  return fill_template(embedded::kReplayTemplateHtml, fills);
}

void write_replay_html(const std::string& path, std::span<const std::uint8_t> recording,
                       std::string_view title) {
  const std::string page = build_replay_html(recording, title);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) throw std::runtime_error("cannot write replay file " + path);
  file.write(page.data(), static_cast<std::streamsize>(page.size()));
  file.close();
  if (!file) throw std::runtime_error("error while writing replay file " + path);
}

}  // namespace sf
