// The replay page is self-contained and carries the recording unchanged (replay_html.h).
#include "viewer/replay_html.h"

#include <gtest/gtest.h>

#include "synthetic_run.h"
#include "viewer/recorder.h"

namespace sf {
namespace {

std::vector<std::uint8_t> base64_decode(std::string_view text) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<std::uint32_t>(kAlphabet.find(c));
    if ((count += 6) >= 8) out.push_back(static_cast<std::uint8_t>(bits >> (count -= 8)));
  }
  return out;
}

TEST(ReplayHtml, Base64MatchesKnownVectors) {
  auto enc = [](std::string_view s) {
    return base64_encode({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
  };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
}

TEST(ReplayHtml, PageIsSelfContainedAndEmbedsTheRecording) {
  test::SyntheticRunParams p;
  p.duration_s = 60;
  test::SyntheticRun run(p);
  Recorder rec(p.every_ticks);
  test::play(
      run, p.every_ticks, [&](const SceneInfo& s) { rec.on_start(s); },
      [&](const Snapshot& s) { rec.on_sample(s); });
  rec.finish(run.events());
  const std::string page = build_replay_html(rec.bytes(), "ARPC <seed 1> & co");

  EXPECT_EQ(page.find("{{SF_"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link rel=\"stylesheet\""), std::string::npos);
  EXPECT_NE(page.find("ARPC &lt;seed 1&gt; &amp; co"), std::string::npos);
  EXPECT_NE(page.find("\"resource\":\"#1e1e1e\""), std::string::npos);  // style reaches the JS
  EXPECT_NE(page.find("function sfDecodeRecording"), std::string::npos);
  EXPECT_NE(page.find("window.sfViewer"), std::string::npos);

  const std::string open = "<script type=\"application/octet-stream\" id=\"sf-data\">";
  const std::size_t start = page.find(open) + open.size();
  const std::size_t end = page.find("</script>", start);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(base64_decode(std::string_view(page).substr(start, end - start)), rec.bytes());
}

}  // namespace
}  // namespace sf
