#include "viewer/time_spec.h"

#include <gtest/gtest.h>

namespace sf {
namespace {

TEST(TimeSpec, ParsesUnits) {
  EXPECT_DOUBLE_EQ(parse_time_spec_s("0.25m"), 15.0);
  EXPECT_DOUBLE_EQ(parse_time_spec_s("2.75min"), 165.0);
  EXPECT_DOUBLE_EQ(parse_time_spec_s("16.25m"), 975.0);
  EXPECT_DOUBLE_EQ(parse_time_spec_s("90s"), 90.0);
  EXPECT_DOUBLE_EQ(parse_time_spec_s("90sec"), 90.0);
  EXPECT_DOUBLE_EQ(parse_time_spec_s("1.5h"), 5400.0);
  EXPECT_DOUBLE_EQ(parse_time_spec_s(" 30s "), 30.0);
  EXPECT_DOUBLE_EQ(parse_time_spec_s("0s"), 0.0);
}

TEST(TimeSpec, RejectsBadSpecsWithOneLineMessage) {
  for (const char* bad : {"", "10", "s", "abc", "-5s", "5x", "1..2m", "2 m s", "nan s", "1e3s",
                          "5 minutes", "99999999999h"}) {
    try {
      parse_time_spec_s(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const TimeSpecError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad time"), std::string::npos);
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
}

TEST(TimeSpec, ParsesLists) {
  EXPECT_EQ(parse_time_list_s("0.25m,1.25m,2m,30s"), (std::vector<double>{15, 75, 120, 30}));
  EXPECT_EQ(parse_time_list_s("5s"), (std::vector<double>{5}));
  EXPECT_THROW(parse_time_list_s("0.25m,,1m"), TimeSpecError);
  EXPECT_THROW(parse_time_list_s(""), TimeSpecError);
  EXPECT_THROW(parse_time_list_s("1m,"), TimeSpecError);
}

TEST(TimeSpec, FrameStemsSortByTime) {
  EXPECT_EQ(frame_file_stem(975.0), "frame_000975.00s");
  EXPECT_EQ(frame_file_stem(15.0), "frame_000015.00s");
  EXPECT_LT(frame_file_stem(90.0), frame_file_stem(165.0));
}

}  // namespace
}  // namespace sf
