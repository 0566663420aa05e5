#pragma once
// Linear Kalman filter of the trunk's position and velocity that fuses the accelerometer (as the
// process input) with the leg kinematics of the stance feet; the foot positions are part of the
// state, as in the MIT Cheetah 3's linear KF (Bledt et al., "MIT Cheetah 3: Design and Control
// of a Robust, Dynamic Quadruped Robot", IROS 2018, state estimation). Orientation is NOT
// estimated here: R and the angular velocity come from the OrientationFilter, which makes the
// model linear.
//
// State (18, world frame):  x = [p (0..2), v (3..5), p_foot_0 .. p_foot_3 (6 + 3 i)]
//   p        trunk COM position (m)            v    trunk COM velocity (m/s)
//   p_foot_i centre of foot i's sphere (m)
// Process (one tick dt), input a = R f_imu + g (world acceleration from the specific force):
//   p      <- p + v dt + a dt^2 / 2
//   v      <- v + a dt
//   p_foot <- p_foot + u_roll_i dt,  u_roll_i = w_shank_i x (r z_world)
// The sphere of radius r rolls without slipping about its contact point, so its centre moves at
// w_shank x r z (about 0.03 m/s in a 1 m/s trot); u_roll is a known input, zero in swing.
// Process noise Q = diag(sp^2, sa^2, sf_i^2) dt with
//   sp = position_noise, sa = accel_noise (densities), and for foot i
//   sf_i^2 = foot_noise^2 + (1 - trust_i) untrusted_foot_noise^2  (a swing foot moves freely).
// Measurements of leg i (6 rows), from the encoders (q, dq), R and w_body:
//   p_foot_i - p = R p_foot_body_i(q)                               (position, H = [-I 0 .. I ..])
//   v = -R (J_i(q) dq + w_body x p_foot_body_i) + u_roll_i          (velocity, H = [0 I 0])
// with noise standard deviations kinematic_position_noise (constant) and
//   sv_i^2 = kinematic_velocity_noise^2 (1 + (1 - trust_i) untrusted_variance_scale),
// so a foot near touch-down or lift-off, or in swing, hardly moves the trunk estimate while its
// own position state follows the leg. trust_i in [0, 1]: 0 in swing, ramping up over
// touchdown_ramp_s after touch-down and down over liftoff_ramp_s before the scheduled lift-off
// (state_estimator.hpp computes it). The legs are processed one after another (exact, since R
// is block diagonal per leg), so a leg with a non-finite reading is simply skipped.
//
// Gravity and the world origin: the world frame has z up, origin on the ground under the trunk
// at the first sample; x, y and the height are observable only through the feet, so they drift
// slowly (reported per metre travelled by the scenario runner).
//
// Robustness: a non-finite input is replaced by a = 0 with extra velocity noise; an update that
// would produce a non-finite state or covariance is discarded. No allocation, exceptions or I/O
// in predict()/update_leg() (fixed-size Eigen only).
#include <array>

#include "cmpc/estimate/estimator_params.hpp"
#include "cmpc/math/types.hpp"

namespace cmpc {

inline constexpr int kKfStates = 6 + 3 * kNumLegs;
inline constexpr int kKfPos = 0;                                    ///< p, world
inline constexpr int kKfVel = 3;                                    ///< v, world
inline constexpr int kKfFoot = 6;                                   ///< p_foot_0, world
inline constexpr int kf_foot(int leg) { return kKfFoot + 3 * leg; } ///< offset of p_foot_leg

using KfVector = Eigen::Matrix<double, kKfStates, 1>;
using KfMatrix = Eigen::Matrix<double, kKfStates, kKfStates>;

/// One stance-leg measurement (see the header comment).
struct LegMeasurement {
  Vec3 p_foot_rel_world_m = Vec3::Zero();  ///< R p_foot_body: foot centre minus trunk COM
  Vec3 v_trunk_world_mps = Vec3::Zero();   ///< the trunk velocity this leg implies
  Vec3 u_roll_world_mps = Vec3::Zero();    ///< rolling velocity of the foot centre (process input)
  Vec3 trust = Vec3::Zero();               ///< [0, 1] per world axis (x, y, z)
  bool slipping = false;                   ///< the foot moves: its state is freed, the leg ignored
};

class PositionVelocityFilter {
 public:
  explicit PositionVelocityFilter(const KalmanFilterParams& params = {}) : params_(params) {}

  /// Starts at trunk position p, velocity v, feet at p + p_foot_rel[i] (each leg's relative
  /// position, world frame), with the initial standard deviations of the parameters.
  void initialise(const Vec3& p_world_m, const Vec3& v_world_mps, const std::array<Vec3, kNumLegs>& p_foot_rel_world_m);
  /// Process step with world acceleration a (m/s^2); `a_valid` false = the accelerometer sample
  /// was lost (a is ignored: constant velocity with dropped_input_accel_sigma extra noise).
  /// `legs` gives each foot's trust (its process noise) and rolling input.
  void predict(const Vec3& a_world_mps2, bool a_valid, const std::array<LegMeasurement, kNumLegs>& legs, double dt_s);
  /// Measurement update with one leg. Returns false (state unchanged) on non-finite data.
  bool update_leg(int leg, const LegMeasurement& m);
  /// Scalar pseudo-measurement p_foot_leg.z = z_world_m with standard deviation sigma_m (the
  /// ground-height prior of state_estimator.hpp). Returns false (state unchanged) on bad data.
  bool update_foot_height(int leg, double z_world_m, double sigma_m);

  bool initialised() const { return initialised_; }
  Vec3 p_world_m() const { return x_.segment<3>(kKfPos); }
  Vec3 v_world_mps() const { return x_.segment<3>(kKfVel); }
  Vec3 p_foot_world_m(int leg) const { return x_.segment<3>(kf_foot(leg)); }
  const KfVector& x() const { return x_; }
  const KfMatrix& P() const { return P_; }

 private:
  KalmanFilterParams params_;
  bool initialised_ = false;
  KfVector x_ = KfVector::Zero();
  KfMatrix P_ = KfMatrix::Identity();
  double last_dt_s_ = 0.001;
};

}  // namespace cmpc
