// Off-screen rendering (src/cmpc/sim/render.hpp): a context without a display, a frame of the
// standing robot that is not blank, the controller's plan drawn as scene geoms, the ffmpeg
// encoder's checks. The off-screen backend is EGL (surfaceless) or OSMesa, whichever works.
#include "cmpc/sim/render.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "cmpc/config/robot_file.hpp"
#include "cmpc/config/scenario_file.hpp"
#include "cmpc/sim/simulation.hpp"

namespace cmpc::sim {
namespace {

Simulation standing_robot() {
  SimulationOptions o;
  o.initial_lying = false;
  o.sensor_noise_scale = 0.0;
  return Simulation(load_robot_model(std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml"), o);
}

ControllerTelemetry all_feet_pushing() {
  ControllerTelemetry t;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    t.contact_scheduled[leg] = leg != 3;  // hind left in swing
    t.f_world_N[leg] = Vec3(10.0, 0.0, 110.0);
    t.foothold_world_m[leg] = Vec3(0.3 * (leg < 2 ? 1 : -1), 0.2 * (leg % 2 ? 1 : -1), 0.0);
  }
  return t;
}

TEST(Render, PlanGeomsAreAddedToTheScene) {
  Simulation sim = standing_robot();
  mjvScene scene;
  mjvOption option;
  mjv_defaultScene(&scene);
  mjv_defaultOption(&option);
  mjv_makeScene(sim.model(), &scene, 1000);
  mjvCamera cam = trunk_tracking_camera(sim.model());
  EXPECT_EQ(cam.type, mjCAMERA_TRACKING);
  mjv_updateScene(sim.model(), sim.data(), &option, nullptr, &cam, mjCAT_ALL, &scene);
  const int before = scene.ngeom;
  add_controller_geoms(sim.model(), sim.data(), all_feet_pushing(), DrawOptions{}, &scene);
  int arrows = 0, discs = 0;
  for (int i = before; i < scene.ngeom; ++i) {
    arrows += scene.geoms[i].type == mjGEOM_ARROW;
    discs += scene.geoms[i].type == mjGEOM_CYLINDER;
  }
  EXPECT_EQ(arrows, 3);  // feet in stance only
  EXPECT_EQ(discs, 4);   // every planned foothold
  // an arrow is force_scale long per newton: |f| = 110.45 N -> 0.28 m at the default 1/400 m/N,
  // long enough to stand out of a leg (about 0.3 m from hip to knee)
  const mjvGeom& g = scene.geoms[before];
  EXPECT_NEAR(g.size[2], 110.45 / 400.0, 2e-3);
  EXPECT_GT(g.size[2], 0.25);
  EXPECT_NEAR(g.size[0], DrawOptions{}.force_arrow_width_m, 1e-6);
  DrawOptions none;
  none.forces = none.footholds = false;
  const int n = scene.ngeom;
  add_controller_geoms(sim.model(), sim.data(), all_feet_pushing(), none, &scene);
  EXPECT_EQ(scene.ngeom, n);
  mjv_freeScene(&scene);
}

TEST(Render, OffscreenFrameOfTheRobotIsNotBlank) {
  std::unique_ptr<OffscreenContext> context;
  try {
    context = std::make_unique<OffscreenContext>("auto");
  } catch (const RenderError& e) {
    FAIL() << "no off-screen OpenGL: " << e.what();
  }
  Simulation sim = standing_robot();
  FrameRenderer renderer(sim.model(), 160, 120);
  std::vector<std::uint8_t> rgb;
  const ControllerTelemetry tel = all_feet_pushing();
  std::string labels, values;
  status_overlay(0.0, OperatorCommand{}, BodyState{}, tel, 42.0, labels, values);
  renderer.render(sim.model(), sim.data(), &tel, labels, values, rgb);
  ASSERT_EQ(rgb.size(), 160u * 120u * 3u);
  const PixelStats s = pixel_stats(rgb);
  EXPECT_GT(s.variance, 100.0) << "blank frame (mean " << s.mean << ") from " << context->backend_name();
  EXPECT_GT(s.mean, 10.0);
  EXPECT_LT(s.mean, 245.0);
  // the plan is drawn: without it (and the overlay) the frame differs
  std::vector<std::uint8_t> bare;
  for (int i = 0; i < 30; ++i) renderer.render(sim.model(), sim.data(), nullptr, "", "", bare);  // camera settles
  renderer.render(sim.model(), sim.data(), &tel, labels, values, rgb);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i) differing += rgb[i] != bare[i];
  EXPECT_GT(differing, 300u);
}

TEST(Render, OverlaysShowTheHeightAboveTheTerrainAndTheRealTimeFactor) {
  ControllerTelemetry tel = all_feet_pushing();
  tel.gait = GaitId::kTrot;
  BodyState truth;
  truth.p_world_m = Vec3(1.0, 0.0, 0.85);  // on a 0.40 m step: 0.45 m above it
  OverlayInputs in;
  in.t_s = 2.0;
  in.height_above_terrain_m = 0.45;
  in.realtime_factor = 0.93;
  std::string labels, values;
  status_overlay(in, OperatorCommand{}, truth, tel, labels, values);
  EXPECT_NE(values.find("0.45 m"), std::string::npos) << values;
  EXPECT_EQ(values.find("0.85 m"), std::string::npos) << values;
  EXPECT_NE(values.find("0.93x real time"), std::string::npos) << values;
  EXPECT_NE(labels.find("height above terrain"), std::string::npos);
  in.realtime_factor = -1.0;  // not measured (yet): not shown
  status_overlay(in, OperatorCommand{}, truth, tel, labels, values);
  EXPECT_EQ(values.find("real time"), std::string::npos);
  // the video's overlay: four lines, with the same height
  video_overlay(in, OperatorCommand{}, truth, tel, labels, values);
  EXPECT_NE(values.find("0.45 m"), std::string::npos) << values;
  EXPECT_NE(values.find("trot"), std::string::npos);
  EXPECT_EQ(std::count(values.begin(), values.end(), '\n'), 3) << values;
  EXPECT_EQ(std::count(labels.begin(), labels.end(), '\n'), 3) << labels;
}

TEST(Render, StatusOverlayNamesGaitVelocityAndContacts) {
  ControllerTelemetry tel = all_feet_pushing();
  tel.gait = GaitId::kTrot;
  OperatorCommand cmd;
  cmd.vx_mps = 1.0;
  std::string labels, values;
  status_overlay(1.5, cmd, BodyState{}, tel, 85.0, labels, values);
  EXPECT_NE(values.find("trot"), std::string::npos);
  EXPECT_NE(values.find("+1.00"), std::string::npos);
  EXPECT_NE(values.find("85 us"), std::string::npos);
  EXPECT_NE(values.find("HL swing"), std::string::npos);
  EXPECT_NE(labels.find("MPC"), std::string::npos);
}

TEST(Render, PixelStatsOfABlankImageIsZero) {
  EXPECT_EQ(pixel_stats(std::vector<std::uint8_t>(300, 77)).variance, 0.0);
  EXPECT_GT(pixel_stats({0, 255, 0, 255}).variance, 1e4);
}

TEST(Render, EncoderChecks) {
  EXPECT_FALSE(find_on_path("sh").empty());
  EXPECT_TRUE(find_on_path("no-such-program-cmpc").empty());
  EXPECT_THROW(VideoEncoder("/tmp/x.mp4", 321, 240, 30), RenderError);  // odd width: not yuv420p
  EXPECT_THROW(OffscreenContext("vulkan"), RenderError);
}

}  // namespace
}  // namespace cmpc::sim
