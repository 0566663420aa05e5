// The felt friction (src/cmpc/estimate/friction_estimate.hpp): slips of loaded stance feet lower
// the MPC's mu towards the ratio that slipped, one bounded step per episode; it recovers without.
#include <gtest/gtest.h>

#include <cmath>

#include "cmpc/estimate/friction_estimate.hpp"

namespace cmpc {
namespace {

constexpr double kDt = 0.001;
constexpr double kMu = 0.6;
constexpr double kWeight = 400.0;  // N

// Foot 0 loaded (200 N), 0.1 s into a stance with 0.1 s left, pushing with fx = ratio fz.
std::array<FrictionFoot, kNumLegs> feet(bool sliding, double ratio, double fz = 200.0) {
  std::array<FrictionFoot, kNumLegs> f{};
  f[0] = FrictionFoot{true, 0.1, 0.1, sliding, Vec3(ratio * fz, 0.0, fz)};
  return f;
}

// Ticks of the same feet; returns the estimate's mu.
double run(const FrictionEstimateParams& p, FrictionEstimate& est, const std::array<FrictionFoot, kNumLegs>& f,
           int ticks) {
  for (int i = 0; i < ticks; ++i) update_friction_estimate(p, kMu, kWeight, f, kDt, est);
  return est.mu;
}

TEST(FrictionEstimate, StaysNominalWithoutSlips) {
  const FrictionEstimateParams p;
  FrictionEstimate est = initial_friction_estimate(p, kMu);
  EXPECT_DOUBLE_EQ(run(p, est, feet(false, 0.55), 5000), kMu);
  EXPECT_EQ(est.slips, 0);
}

TEST(FrictionEstimate, OneSlipLowersByAtMostMaxStepOncePerEpisode) {
  const FrictionEstimateParams p;
  FrictionEstimate est = initial_friction_estimate(p, kMu);
  // sliding for 50 ms at ratio 0.5: one slip, after slip_time_s
  const int before = static_cast<int>(p.slip_time_s / kDt) - 1;
  EXPECT_DOUBLE_EQ(run(p, est, feet(true, 0.5), before), kMu);
  run(p, est, feet(true, 0.5), 1);
  EXPECT_EQ(est.slips, 1);
  EXPECT_NEAR(est.mu, (1.0 - p.max_step) * kMu, 1e-12);  // margin x 0.5 = 0.35 is further: one step
  const double after_one = est.mu;
  run(p, est, feet(true, 0.5), 40);
  EXPECT_EQ(est.slips, 1);
  EXPECT_GT(est.mu, after_one);  // recovering while the same episode goes on
}

TEST(FrictionEstimate, RepeatedSlipsConvergeToMarginTimesTheRatio) {
  const FrictionEstimateParams p;
  FrictionEstimate est = initial_friction_estimate(p, kMu);
  for (int episode = 0; episode < 20; ++episode) {
    run(p, est, feet(true, 0.5), 20);
    run(p, est, feet(false, 0.5), 1);
  }
  EXPECT_EQ(est.slips, 20);
  EXPECT_NEAR(est.mu, p.margin * 0.5, 0.02 * p.recovery_per_s);  // less the 11 ticks of recovery since the last slip
}

TEST(FrictionEstimate, TheDirectionThePyramidHoldsIsTheOneThatSlipped) {
  // a diagonal push (fx = fy): the pyramid's bound in that direction is mu / cos 45 deg, so mu
  // goes to margin x the ratio x cos 45 deg = margin x |fx| / fz
  FrictionEstimateParams p;
  p.max_step = 1.0;
  FrictionEstimate est = initial_friction_estimate(p, kMu);
  std::array<FrictionFoot, kNumLegs> f{};
  f[2] = FrictionFoot{true, 0.1, 0.1, true, Vec3(100.0, -100.0, 200.0)};
  run(p, est, f, 10);
  EXPECT_NEAR(est.mu, p.margin * 0.5, 1e-12);
}

TEST(FrictionEstimate, FeetThatCannotTellAreNotJudged) {
  const FrictionEstimateParams p;
  auto judged = [&](std::array<FrictionFoot, kNumLegs> f) {
    FrictionEstimate est = initial_friction_estimate(p, kMu);
    run(p, est, f, 50);
    return est.slips > 0;
  };
  EXPECT_TRUE(judged(feet(true, 0.5)));
  auto f = feet(true, 0.5);
  f[0].time_in_contact_s = 0.5 * p.settle_s;  // just landed
  EXPECT_FALSE(judged(f));
  f = feet(true, 0.5);
  f[0].stance_time_left_s = 0.5 * p.settle_s;  // unloading before lift-off
  EXPECT_FALSE(judged(f));
  f = feet(true, 0.5);
  f[0].contact = false;
  EXPECT_FALSE(judged(f));
  EXPECT_FALSE(judged(feet(true, 0.5, 0.5 * p.min_load_fraction * kWeight)));  // barely loaded
  EXPECT_FALSE(judged(feet(true, 0.05)));  // implies mu below min_mu: an edge, not the friction
}

TEST(FrictionEstimate, RecoversToNominalAndNeverBelowTheFloor) {
  FrictionEstimateParams p;
  p.max_step = 1.0;
  FrictionEstimate est = initial_friction_estimate(p, kMu);
  run(p, est, feet(true, p.min_mu / p.margin + 0.01), 20);
  EXPECT_GE(est.mu, p.min_mu);
  EXPECT_LT(est.mu, p.min_mu + 0.02);
  const double low = est.mu;
  const double rise_s = 1.0;
  run(p, est, feet(false, 0.5), static_cast<int>(rise_s / kDt));
  EXPECT_NEAR(est.mu, low + p.recovery_per_s * rise_s, 1e-9);
  run(p, est, feet(false, 0.5), 100000);
  EXPECT_DOUBLE_EQ(est.mu, kMu);
}

TEST(FrictionEstimate, DisabledIsTheNominalMu) {
  FrictionEstimateParams p;
  p.enabled = false;
  FrictionEstimate est = initial_friction_estimate(p, kMu);
  EXPECT_DOUBLE_EQ(run(p, est, feet(true, 0.5), 100), kMu);
  EXPECT_EQ(est.slips, 0);
}

TEST(FrictionEstimate, ContactPointSlidesAlongTheGroundOnly) {
  const FrictionEstimateParams p;
  EXPECT_TRUE(contact_point_sliding(p, Vec3(0.4, 0.0, 0.0)));
  EXPECT_TRUE(contact_point_sliding(p, Vec3(0.25, 0.25, 0.1)));
  EXPECT_FALSE(contact_point_sliding(p, Vec3(0.2, 0.1, 0.0)));   // still
  EXPECT_FALSE(contact_point_sliding(p, Vec3(0.5, 0.0, -0.5)));  // reaching down, not on the ground
  EXPECT_FALSE(contact_point_sliding(p, Vec3(std::nan(""), 0.0, 0.0)));
}

// On a slope the ratio that slipped is read in the ground's frame: a foot braking down a 15 deg
// slope with a world force of ratio 0.2 (what the level pyramid would call safe) pushes at
// (0.2 + tan 15) / (1 - 0.2 tan 15) = 0.50 of its normal force along the ground.
TEST(FrictionEstimate, OnASlopeTheRatioIsTheGroundsFrames) {
  FrictionEstimateParams p;
  p.max_step = 1.0;
  const double theta = 15.0 * 3.14159265358979323846 / 180.0;
  const Vec3 n(std::sin(theta), 0.0, std::cos(theta));  // the ground falls towards +x
  FrictionEstimate est = initial_friction_estimate(p, kMu);
  std::array<FrictionFoot, kNumLegs> f{};
  f[1] = FrictionFoot{true, 0.1, 0.1, true, Vec3(-0.2 * 200.0, 0.0, 200.0)};
  for (int i = 0; i < 10; ++i) update_friction_estimate(p, kMu, kWeight, f, kDt, est, n);
  const double ground_ratio = (0.2 + std::tan(theta)) / (1.0 - 0.2 * std::tan(theta));
  EXPECT_EQ(est.slips, 1);
  EXPECT_NEAR(est.mu, p.margin * ground_ratio, 1e-9);
  // level ground: the world's ratio, which is below min_mu here and so not taken for the friction
  FrictionEstimate level = initial_friction_estimate(p, kMu);
  for (int i = 0; i < 10; ++i) update_friction_estimate(p, kMu, kWeight, f, kDt, level, Vec3::UnitZ());
  EXPECT_EQ(level.slips, 0);
  EXPECT_DOUBLE_EQ(level.mu, kMu);
}

}  // namespace
}  // namespace cmpc
