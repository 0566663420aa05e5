#pragma once
// A minimal proprioceptive state estimate, used when a scenario does not hand the controller the
// true state: orientation from the IMU's quaternion, angular velocity from the gyro, and trunk
// velocity from the stance legs' kinematics (v = -(R J dq + omega x R p_foot), averaged over the
// feet on the ground) blended with the integrated accelerometer; position integrated from it.
#include <array>

#include "cmpc/control/io.hpp"
#include "cmpc/robot/leg_model.hpp"

namespace cmpc {

struct LegOdometryParams {
  double velocity_blend = 0.2;   ///< per tick weight of the kinematic velocity vs. the accelerometer
  double gravity_mps2 = 9.81;
};

class LegOdometry {
 public:
  explicit LegOdometry(const LegOdometryParams& params = {}) : params_(params) {}
  /// Start from a known pose (height from the feet, x-y at the origin, velocity zero).
  void reset(const Vec3& p_world_m);
  /// One tick. `dyn` holds each leg's kinematics (p, v of the foot in the body frame).
  const BodyState& update(const SensorReadings& sensors, const std::array<LegDynamics, kNumLegs>& dyn,
                          const std::array<bool, kNumLegs>& contact, double dt_s);
  const BodyState& state() const { return state_; }

 private:
  LegOdometryParams params_;
  BodyState state_;
};

}  // namespace cmpc
