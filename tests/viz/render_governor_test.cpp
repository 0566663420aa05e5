// The viewer's render governor (src/cmpc/sim/viewer.hpp): the quality level goes down while the
// frames fall behind real time, up again when they keep up with room to spare, and a level that
// fell behind is not retried at once. Pure logic on made-up frame timings: no window, no GL.
#include <gtest/gtest.h>

#include "cmpc/sim/viewer.hpp"

namespace cmpc::sim {
namespace {

/// `seconds` of wall time in frames of 50 ms, each running rtf x its wall time of simulation and
/// drawing for draw_fraction of it.
void run(RenderGovernor& g, double seconds, double rtf, double draw_fraction, bool running = true) {
  constexpr double kFrame_s = 0.05;
  for (double t = 0.0; t < seconds - 1e-9; t += kFrame_s) g.frame(kFrame_s, rtf * kFrame_s, draw_fraction * kFrame_s, running);
}

TEST(RenderGovernor, LowersTheQualityWhileBehindAndStopsAtTheCheapest) {
  RenderGovernor g(RenderGovernor::Params{});
  EXPECT_EQ(g.level(), 0);
  EXPECT_LT(g.realtime_factor(), 0.0);  // no window closed yet
  run(g, 1.0, 0.42, 0.9);
  EXPECT_EQ(g.level(), 1);
  EXPECT_NEAR(g.realtime_factor(), 0.42, 1e-9);
  run(g, 10.0, 0.42, 0.9);
  EXPECT_EQ(g.level(), kRenderLevels - 1);
}

TEST(RenderGovernor, HoldsALevelThatKeepsUp) {
  RenderGovernor g(RenderGovernor::Params{});
  run(g, 2.0, 0.6, 0.9);  // two windows behind: level 2
  ASSERT_EQ(g.level(), 2);
  run(g, 60.0, 1.0, 0.6);  // keeping up, but drawing takes most of the frame: no room to go up
  EXPECT_EQ(g.level(), 2);
  EXPECT_NEAR(g.realtime_factor(), 1.0, 1e-9);
}

TEST(RenderGovernor, RaisesTheQualityWithRoomToSpareButDoesNotRetryAFailedLevelAtOnce) {
  RenderGovernor::Params p;
  RenderGovernor g(p);
  run(g, 1.0, 0.5, 0.9);  // level 0 fell behind
  ASSERT_EQ(g.level(), 1);
  run(g, p.retry_s - 2.0, 1.0, 0.1);  // room to spare, but level 0 failed less than retry_s ago
  EXPECT_EQ(g.level(), 1);
  run(g, 3.0, 1.0, 0.1);
  EXPECT_EQ(g.level(), 0);
}

TEST(RenderGovernor, PausedFramesAreNotCounted) {
  RenderGovernor g(RenderGovernor::Params{});
  run(g, 30.0, 0.0, 0.9, false);  // paused: no simulated time, but not behind
  EXPECT_EQ(g.level(), 0);
  EXPECT_LT(g.realtime_factor(), 0.0);
  EXPECT_EQ(g.time_at_level_s()[0], 0.0);
}

TEST(RenderGovernor, TargetsTheSpeedAskedFor) {
  RenderGovernor::Params p;
  p.target_rtf = 0.5;  // `cmpc view --speed 0.5`: half real time is keeping up
  RenderGovernor g(p);
  run(g, 5.0, 0.5, 0.5);
  EXPECT_EQ(g.level(), 0);
  run(g, 1.0, 0.3, 0.5);
  EXPECT_EQ(g.level(), 1);
}

TEST(RenderGovernor, LevelsGetCheaperInOrder) {
  for (int level = 1; level < kRenderLevels; ++level) {
    const RenderQuality a = render_quality(level - 1), b = render_quality(level);
    EXPECT_TRUE(a.multisampling >= b.multisampling && a.shadows >= b.shadows && a.reflections >= b.reflections &&
                a.resolution_scale >= b.resolution_scale)
        << "level " << level << " costs more than level " << level - 1;
    EXPECT_TRUE(a.multisampling != b.multisampling || a.shadows != b.shadows ||
                a.resolution_scale != b.resolution_scale)
        << "level " << level << " is level " << level - 1 << " again";
  }
  EXPECT_STREQ(render_quality_name(0), "full");
  EXPECT_GT(render_quality(kRenderLevels - 1).resolution_scale, 0.2);
}

}  // namespace
}  // namespace cmpc::sim
