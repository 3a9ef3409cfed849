#include "toyrun/uniforms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace toyrun {
namespace {

void expect_mouse(const Mouse& m, float x, float y, float z, float w) {
  EXPECT_FLOAT_EQ(m.x, x);
  EXPECT_FLOAT_EQ(m.y, y);
  EXPECT_FLOAT_EQ(m.z, z);
  EXPECT_FLOAT_EQ(m.w, w);
}

TEST(MouseTracker, NeverClickedIsAllZero) {
  MouseTracker t;
  t.move(100, 200);  // hovering does not count
  const Mouse m = t.next_frame();
  expect_mouse(m, 0, 0, 0, 0);
  EXPECT_FALSE(std::signbit(m.z));
  EXPECT_FALSE(std::signbit(m.w));
}

TEST(MouseTracker, ClickHoldReleaseSequence) {
  MouseTracker t;
  t.press(10, 20);
  expect_mouse(t.next_frame(), 10, 20, 10, 20);  // click frame: z > 0, w > 0
  t.move(30, 40);
  expect_mouse(t.next_frame(), 30, 40, 10, -20);  // held: z > 0, w < 0
  expect_mouse(t.next_frame(), 30, 40, 10, -20);
  t.release();
  expect_mouse(t.next_frame(), 30, 40, -10, -20);  // released: z < 0, w < 0
  t.move(50, 60);                                  // not held: xy stay
  expect_mouse(t.next_frame(), 30, 40, -10, -20);
  t.press(5, 6);
  expect_mouse(t.next_frame(), 5, 6, 5, 6);
}

TEST(MouseTracker, ClickAndReleaseWithinOneFrame) {
  MouseTracker t;
  t.press(7, 8);
  t.release();
  expect_mouse(t.next_frame(), 7, 8, -7, 8);  // the click is still reported once
  expect_mouse(t.next_frame(), 7, 8, -7, -8);
}

TEST(DateFromUnix, KnownTimestampInUtc) {
  // 2024-02-29T12:34:56.25Z: 19782 days after 1970-01-01 (54 years, 13 of them leap, plus
  // 31 + 28 days) = 1709164800 s, plus 12*3600 + 34*60 + 56 = 45296 s.
  const Date d = date_from_unix(1709164800.0 + 45296.25, true);
  EXPECT_EQ(d.year, 2024.0f);
  EXPECT_EQ(d.month, 1.0f);
  EXPECT_EQ(d.day, 29.0f);
  EXPECT_FLOAT_EQ(d.seconds, 45296.25f);
}

TEST(DateFromUnix, EpochAndNegativeFraction) {
  const Date epoch = date_from_unix(0, true);
  EXPECT_EQ(epoch.year, 1970.0f);
  EXPECT_EQ(epoch.month, 0.0f);
  EXPECT_EQ(epoch.day, 1.0f);
  EXPECT_EQ(epoch.seconds, 0.0f);
  // 0.75 s before the epoch is 1969-12-31 23:59:59.25.
  const Date before = date_from_unix(-0.75, true);
  EXPECT_EQ(before.year, 1969.0f);
  EXPECT_EQ(before.month, 11.0f);
  EXPECT_EQ(before.day, 31.0f);
  EXPECT_FLOAT_EQ(before.seconds, 86399.25f);
}

TEST(DateFromUnix, LocalTimeKeepsTheFraction) {
  // Every zone is a whole number of seconds off UTC, so the fraction survives.
  const Date d = date_from_unix(1709164800.0 + 45296.25, false);
  EXPECT_NEAR(d.seconds - std::floor(d.seconds), 0.25, 1e-3);
  EXPECT_GE(d.seconds, 0.0f);
  EXPECT_LT(d.seconds, 86400.0f);
  EXPECT_GE(d.month, 0.0f);
  EXPECT_LE(d.month, 11.0f);
}

TEST(DateParse, FullAndDateOnly) {
  Result<Date> d = parse_date("2024-02-29T12:34:56.25");
  ASSERT_TRUE(d.ok()) << d.error().format();
  EXPECT_EQ(d->year, 2024.0f);
  EXPECT_EQ(d->month, 1.0f);
  EXPECT_EQ(d->day, 29.0f);
  EXPECT_FLOAT_EQ(d->seconds, 45296.25f);
  d = parse_date("2023-12-31");
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->month, 11.0f);
  EXPECT_EQ(d->day, 31.0f);
  EXPECT_EQ(d->seconds, 0.0f);
  d = parse_date("2023-01-02T01:02");
  ASSERT_TRUE(d.ok());
  EXPECT_FLOAT_EQ(d->seconds, 3720.0f);
  d = parse_date("2023-01-02 00:00:01");
  ASSERT_TRUE(d.ok());
  EXPECT_FLOAT_EQ(d->seconds, 1.0f);
}

TEST(DateParse, Errors) {
  for (const char* bad :
       {"2023-02-29", "2024-13-01", "2024-00-10", "2024-1-1", "yesterday", "2024-02-29T24:00:00",
        "2024-02-29T12:60", "2024-02-29T12:00:00.", "2024-02-29T12:00:00Z", ""}) {
    Result<Date> d = parse_date(bad);
    ASSERT_FALSE(d.ok()) << bad;
    EXPECT_EQ(d.error().kind, ErrorKind::kUsage) << bad;
    // The core names the value; the front end adds the flag or field it came from.
    std::string named = "'";  // appended, not "'" + s: GCC 12's false -Wrestrict (bug 105329)
    named += bad;
    named += "': ";
    EXPECT_EQ(d.error().message.rfind(named, 0), 0u) << d.error().message;
    EXPECT_EQ(d.error().message.find("--"), std::string::npos) << d.error().message;
  }
  EXPECT_NE(parse_date("2024-13-01").error().message.find("month 13"), std::string::npos);
}

TEST(FixedTimestep, FrameOnlyGivesTime) {
  const FrameTiming t = fixed_timestep(30, std::nullopt, 60);
  EXPECT_EQ(t.frame, 30);
  EXPECT_FLOAT_EQ(t.time, 0.5f);
  EXPECT_FLOAT_EQ(t.time_delta, 1.0f / 60.0f);
  EXPECT_FLOAT_EQ(t.frame_rate, 60.0f);
}

TEST(FixedTimestep, NothingGivenIsFrameZero) {
  const FrameTiming t = fixed_timestep(std::nullopt, std::nullopt, 30);
  EXPECT_EQ(t.frame, 0);
  EXPECT_EQ(t.time, 0.0f);
  EXPECT_FLOAT_EQ(t.time_delta, 1.0f / 30.0f);
  EXPECT_FLOAT_EQ(t.frame_rate, 30.0f);
}

TEST(FixedTimestep, TimeOnlyGivesFloorFrame) {
  EXPECT_EQ(fixed_timestep(std::nullopt, 2.0, 30).frame, 60);
  EXPECT_EQ(fixed_timestep(std::nullopt, 0.99, 60).frame, 59);   // 59.4
  EXPECT_EQ(fixed_timestep(std::nullopt, 0.29, 100).frame, 29);  // 0.29 * 100 is 28.999...
  EXPECT_FLOAT_EQ(fixed_timestep(std::nullopt, 1.25, 60).time, 1.25f);
  EXPECT_EQ(fixed_timestep(std::nullopt, -1.0, 60).frame, 0);
}

TEST(FixedTimestep, BothGivenAreKept) {
  const FrameTiming t = fixed_timestep(10, 5.0, 60);
  EXPECT_EQ(t.frame, 10);
  EXPECT_FLOAT_EQ(t.time, 5.0f);
}

TEST(FixedTimestep, BadRateFallsBackTo60) {
  const FrameTiming t = fixed_timestep(60, std::nullopt, 0);
  EXPECT_FLOAT_EQ(t.frame_rate, 60.0f);
  EXPECT_FLOAT_EQ(t.time, 1.0f);
}

TEST(UniformChannelResolution, PerType) {
  using R = std::array<float, 3>;
  EXPECT_EQ(channel_resolution(ChannelType::kTexture2D, 640, 480), (R{640, 480, 1}));
  EXPECT_EQ(channel_resolution(ChannelType::kBuffer, 800, 450), (R{800, 450, 1}));
  EXPECT_EQ(channel_resolution(ChannelType::kCubeMap, 1024, 1024), (R{1024, 1024, 1}));
  EXPECT_EQ(channel_resolution(ChannelType::kKeyboard, 0, 0), (R{256, 3, 1}));
  EXPECT_EQ(channel_resolution(ChannelType::kNone, 64, 64), (R{0, 0, 0}));
}

TEST(UniformParseMouse, FourAndTwoValues) {
  Result<Mouse> m = parse_mouse("1,2,3,4");
  ASSERT_TRUE(m.ok());
  expect_mouse(*m, 1, 2, 3, 4);
  m = parse_mouse(" 10.5 , 20 ");
  ASSERT_TRUE(m.ok());
  expect_mouse(*m, 10.5f, 20, 10.5f, -20);  // held since an earlier click there
  m = parse_mouse("1,2,-3,-4");
  ASSERT_TRUE(m.ok());
  expect_mouse(*m, 1, 2, -3, -4);
}

TEST(UniformParseMouse, Errors) {
  for (const char* bad : {"1,2,3", "a,b", "", "1,,2,3", "1,2,3,4,5", "1;2"}) {
    Result<Mouse> m = parse_mouse(bad);
    ASSERT_FALSE(m.ok()) << bad;
    EXPECT_EQ(m.error().kind, ErrorKind::kUsage) << bad;
    // The core names the value; the front end adds the flag or field it came from.
    std::string named = "'";  // appended, not "'" + s: GCC 12's false -Wrestrict (bug 105329)
    named += bad;
    named += "': ";
    EXPECT_EQ(m.error().message.rfind(named, 0), 0u) << m.error().message;
    EXPECT_EQ(m.error().message.find("--"), std::string::npos) << m.error().message;
  }
}

}  // namespace
}  // namespace toyrun
