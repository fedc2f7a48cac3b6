// Trajectory CSV parsing (columns by name, optional value/action, errors naming the line and
// column) and the episode.csv format.
#include "cac/render/trajectory_csv.h"

#include <gtest/gtest.h>

#include "cac/base/error.h"

namespace cac::render {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_trajectory_csv(text, "traj.csv");
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryCsv, ReadsReplayOutput) {
  const auto s = parse_trajectory_csv(
      "t,x,x_dot,theta,theta_dot\n0,0,0,0.1,0\n0.01,1e-3,0.1,0.09,-1\n", "replay.csv");
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[1].t, 0.01);
  EXPECT_EQ(s[1].state.x, 1e-3);
  EXPECT_EQ(s[1].state.theta_dot, -1.0);
  EXPECT_FALSE(s[1].has_value());
  EXPECT_EQ(s[1].action, 0.0);
}

TEST(TrajectoryCsv, ColumnsByNameWithOptionalOnes) {
  const auto s = parse_trajectory_csv(
      "action,theta_dot,theta,x_dot,x,t,value,extra\r\n5,4,3,2,1,0,0.5,zzz\r\n\n", "a.csv");
  ASSERT_EQ(s.size(), 1U);  // CRLF and a blank line tolerated, unknown columns ignored
  EXPECT_EQ(s[0].state.x, 1.0);
  EXPECT_EQ(s[0].state.x_dot, 2.0);
  EXPECT_EQ(s[0].state.theta, 3.0);
  EXPECT_EQ(s[0].state.theta_dot, 4.0);
  EXPECT_EQ(s[0].action, 5.0);
  EXPECT_EQ(s[0].value, 0.5);
}

TEST(TrajectoryCsv, ErrorsNameFileLineAndColumn) {
  EXPECT_NE(error_of("t,x,x_dot,theta\n0,0,0,0\n").find("theta_dot"), std::string::npos);
  const std::string bad = error_of("t,x,x_dot,theta,theta_dot\n0,0,0,0,0\n0.1,0,abc,0,0\n");
  EXPECT_NE(bad.find("traj.csv"), std::string::npos);
  EXPECT_NE(bad.find("line 3"), std::string::npos);
  EXPECT_NE(bad.find("x_dot"), std::string::npos);
  EXPECT_NE(error_of("t,x,x_dot,theta,theta_dot\n0,0,0,0\n").find("fields"), std::string::npos);
  EXPECT_NE(error_of("t,x,x_dot,theta,theta_dot\n0,0,0,nan,0\n").find("finite"), std::string::npos);
  EXPECT_NE(error_of("t,x,x_dot,theta,theta_dot\n").find("no rows"), std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("t,x,x_dot,theta,theta_dot\n1,0,0,0,0\n1,0,0,0,0\n").find("increase"),
            std::string::npos);
}

TEST(TrajectoryCsv, MissingFileIsUsageError) {
  EXPECT_THROW(read_trajectory_csv("/nonexistent/traj.csv"), UsageError);
}

TEST(TrajectoryCsv, EpisodeCsvRoundTripsExactly) {
  FrameInfo a;
  a.t = 0.02;
  a.state = {0.1, -0.2, 0.123456789012345, 3.0};
  a.action = -10.0;
  FrameInfo b = a;
  b.t = 0.04;
  b.state.x = 1.0 / 3.0;
  const std::string csv = format_episode_csv({a, b});
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,x_dot,theta,theta_dot,action");
  const auto back = parse_trajectory_csv(csv, "episode.csv");
  ASSERT_EQ(back.size(), 2U);
  EXPECT_EQ(back[0].state.theta, a.state.theta);  // shortest round-trip form loses nothing
  EXPECT_EQ(back[1].state.x, b.state.x);
  EXPECT_EQ(back[1].action, -10.0);
}

}  // namespace
}  // namespace cac::render
