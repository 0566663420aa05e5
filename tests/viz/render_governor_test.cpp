// The viewer's render governor (src/cmpc/sim/viewer.hpp): the quality level goes down while the
// frames fall behind real time, up again when they keep up with room to spare, and a level that
// fell behind is not retried at once. Pure logic on made-up frame timings: no window, no GL.
#include <gtest/gtest.h>

#include "cmpc/sim/viewer.hpp"

namespace cmpc::sim {
namespace {

/// `seconds` of wall time in frames of frame_s, each running rtf x its wall time of simulation and
/// drawing for draw_fraction of it.
void run(RenderGovernor& g, double seconds, double rtf, double draw_fraction, bool running = true,
         double frame_s = 0.05) {
  for (double t = 0.0; t < seconds - 1e-9; t += frame_s) g.frame(frame_s, rtf * frame_s, draw_fraction * frame_s, running);
}

RenderGovernor::Params from_full_quality() {
  RenderGovernor::Params p;
  p.start_level = 0;
  p.settling_frames = 0;  // every frame counts: windows close on the half second
  return p;
}

TEST(RenderGovernor, TheFirstFrameAtALevelIsNotCounted) {
  RenderGovernor::Params p;
  p.start_level = 0;
  RenderGovernor g(p);
  g.frame(2.0, 0.1, 2.0, true);  // the first frame compiles shaders: slow, but not held against level 0
  EXPECT_EQ(g.level(), 0);
  EXPECT_LT(g.realtime_factor(), 0.0);
  run(g, 0.5, 1.0, 0.5);
  EXPECT_EQ(g.level(), 0);
  EXPECT_NEAR(g.realtime_factor(), 1.0, 1e-9);
}

TEST(RenderGovernor, StartsCheapByDefault) {
  EXPECT_EQ(RenderGovernor(RenderGovernor::Params{}).level(), 3);
}

TEST(RenderGovernor, LowersTheQualityWhileBehindAndStopsAtTheCheapest) {
  RenderGovernor g(from_full_quality());
  EXPECT_EQ(g.level(), 0);
  EXPECT_LT(g.realtime_factor(), 0.0);  // no window closed yet
  run(g, 0.5, 0.8, 0.9);  // a little behind: one level
  EXPECT_EQ(g.level(), 1);
  EXPECT_NEAR(g.realtime_factor(), 0.8, 1e-9);
  run(g, 0.5, 0.42, 0.9);  // far behind: two levels
  EXPECT_EQ(g.level(), 3);
  run(g, 10.0, 0.42, 0.9);
  EXPECT_EQ(g.level(), kRenderLevels - 1);
}

TEST(RenderGovernor, KeepingUpAtALowFrameRateIsBehindToo) {
  RenderGovernor g(from_full_quality());
  run(g, 1.0, 1.0, 0.9, true, 0.1);  // real time at 10 fps
  EXPECT_GE(g.level(), 1);
}

TEST(RenderGovernor, HoldsALevelThatKeepsUpWithoutRoomForMore) {
  RenderGovernor g(from_full_quality());
  run(g, 1.0, 0.6, 0.9);  // two windows behind: level 2
  ASSERT_EQ(g.level(), 2);
  run(g, 60.0, 1.0, 0.6);  // keeping up at 20 fps, 30 ms of drawing a frame: 3x that is too much
  EXPECT_EQ(g.level(), 2);
  EXPECT_NEAR(g.realtime_factor(), 1.0, 1e-9);
}

TEST(RenderGovernor, RaisesTheQualityWithRoomToSpareButDoesNotRetryAFailedLevelAtOnce) {
  RenderGovernor::Params p = from_full_quality();
  RenderGovernor g(p);
  run(g, 0.5, 0.8, 0.9);  // level 0 fell behind
  ASSERT_EQ(g.level(), 1);
  const double fast = 1.0 / 60.0;  // 60 fps, 3 ms of drawing a frame
  run(g, p.retry_s - 2.0, 1.0, 0.18, true, fast);
  EXPECT_EQ(g.level(), 1);
  run(g, 3.0, 1.0, 0.18, true, fast);
  EXPECT_EQ(g.level(), 0);
}

TEST(RenderGovernor, ClimbsFromTheStartLevelOnAFastMachine) {
  RenderGovernor g(RenderGovernor::Params{});
  run(g, 10.0, 1.0, 0.18, true, 1.0 / 60.0);
  EXPECT_EQ(g.level(), 0);
}

TEST(RenderGovernor, PausedFramesAreNotCounted) {
  RenderGovernor g(from_full_quality());
  run(g, 30.0, 0.0, 0.9, false);  // paused: no simulated time, but not behind
  EXPECT_EQ(g.level(), 0);
  EXPECT_LT(g.realtime_factor(), 0.0);
  EXPECT_EQ(g.time_at_level_s()[0], 0.0);
}

TEST(RenderGovernor, TargetsTheSpeedAskedFor) {
  RenderGovernor::Params p = from_full_quality();
  p.target_rtf = 0.5;  // `cmpc view --speed 0.5`: half real time is keeping up
  RenderGovernor g(p);
  run(g, 5.0, 0.5, 0.5);
  EXPECT_EQ(g.level(), 0);
  run(g, 0.5, 0.4, 0.5);
  EXPECT_EQ(g.level(), 1);
}

TEST(RenderGovernor, AFixedLevelStays) {
  RenderGovernor::Params p;
  p.start_level = 1;
  p.adapt = false;
  RenderGovernor g(p);
  run(g, 5.0, 0.2, 0.9);
  EXPECT_EQ(g.level(), 1);
  EXPECT_NEAR(g.realtime_factor(), 0.2, 1e-9);  // still measured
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
