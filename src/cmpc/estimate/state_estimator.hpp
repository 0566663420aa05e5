#pragma once
// The proprioceptive state estimator of the controller (`estimator: kalman`): IMU and joint
// encoders only, two stages as on the MIT Cheetah 3:
//   1. OrientationFilter: R (body -> world) and w_body from the IMU quaternion and gyro.
//   2. PositionVelocityFilter: p, v (world) from the accelerometer (process input
//      a = R f_imu + g) and the stance legs' kinematics (forward kinematics and Jacobian of the
//      current encoder readings, robot/leg_model.hpp).
// Foot trust (kalman_filter.hpp) comes from the controller's contact state and the gait
// schedule, passed per tick in EstimatorContacts:
//   trust_i = 0                                                     foot not in contact
//           = min(1, t_since_touchdown / touchdown_ramp_s)
//             * min(1, t_to_liftoff / liftoff_ramp_s)               in contact
// (t_to_liftoff only while the schedule says stance; an early touch-down has no scheduled end).
// Ground-height prior: once a foot has settled (z trust 1) its height is pinned (a scalar
// pseudo-measurement, foothold_height_noise_m per tick) to the height the ground is predicted to
// have there, which removes the ~1 cm per step drift of the foot sinking into the soft ground
// and springing back. The prediction is one of two hypotheses about the surface the footholds
// lie on, whichever is closer to where the leg kinematics put the foot:
//   level: as high as this foot's previous foothold (flat ground, the same stair tread);
//   plane: on the least-squares plane z = a + b x + c y through this foot's previous foothold
//          and the other three feet's latest footholds (their settled stance positions), used
//          only when those four points lie within foothold_plane_tolerance_m of it (a ramp);
// and no prior at all for this stance when neither is within foothold_step_gate_m (a new stair
// step, debris). The choice is made once per stance, when the foot settles.
// Output: BodyState (p, v, R, rpy, w world). World frame: origin on the ground under the trunk
// at the first sample (the ground under the feet is z = 0 then), z up, yaw as the IMU's.
// No allocation, exceptions or I/O in update().
#include <array>

#include "cmpc/common/robot_io.hpp"
#include "cmpc/estimate/estimator_params.hpp"
#include "cmpc/estimate/kalman_filter.hpp"
#include "cmpc/estimate/orientation_filter.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

/// What the controller knows about one foot's contact, at the tick's start.
struct LegContactInfo {
  bool contact = true;           ///< the controller treats the foot as on the ground
  bool scheduled_stance = true;  ///< the gait schedules stance now
  double time_left_s = 1.0;      ///< until the scheduled stance (or swing) ends
};
using EstimatorContacts = std::array<LegContactInfo, kNumLegs>;

class StateEstimator {
 public:
  /// `robot` is copied (leg kinematics, foot radius, gravity are read from it).
  StateEstimator(const RobotModel& robot, const EstimatorParams& params);

  /// Forget the state; the next tick re-initialises from the sensors (feet on the ground).
  void reset();
  /// One 1 kHz tick: the sensors of this tick, the contact state of the previous one.
  const BodyState& update(const SensorReadings& sensors, const EstimatorContacts& contacts, double dt_s);

  const BodyState& state() const { return state_; }
  const PositionVelocityFilter& kalman() const { return kf_; }
  const OrientationFilter& orientation() const { return orientation_; }
  /// Trust used for each foot on the last tick, per world axis.
  const std::array<Vec3, kNumLegs>& trust() const { return trust_; }
  /// Feet judged slipping on the last tick (ignored, their position state freed).
  const std::array<bool, kNumLegs>& slipping() const { return slipping_; }
  /// Ticks on which the IMU sample or a leg's encoders were rejected (diagnostics).
  long rejected_imu_samples() const { return rejected_imu_; }
  long rejected_leg_samples() const { return rejected_legs_; }

 private:
  void leg_measurements(const SensorReadings& s, const EstimatorContacts& contacts, double dt_s);
  void initialise_kalman();
  void detect_slips();

  RobotModel robot_;
  EstimatorParams params_;
  OrientationFilter orientation_;
  PositionVelocityFilter kf_;
  std::array<LegMeasurement, kNumLegs> meas_{};
  std::array<bool, kNumLegs> meas_ok_{};
  std::array<double, kNumLegs> t_since_touchdown_s_{};
  std::array<bool, kNumLegs> was_contact_{};
  std::array<Vec3, kNumLegs> trust_{};
  std::array<bool, kNumLegs> slipping_{};
  double predicted_foothold_z(int leg) const;
  std::array<Vec3, kNumLegs> foothold_world_m_{};      ///< settled position of each foot's last stance
  std::array<double, kNumLegs> prior_z_world_m_{};     ///< the height this stance's prior pins the foot to
  std::array<int, kNumLegs> prior_state_{};            ///< this stance: 0 undecided, 1 prior on, -1 off (a step)
  long rejected_imu_ = 0;
  long rejected_legs_ = 0;
  BodyState state_;
};

}  // namespace cmpc
