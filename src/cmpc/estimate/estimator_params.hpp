#pragma once
// Tuning of the proprioceptive state estimator (orientation_filter.hpp, kalman_filter.hpp),
// read from the `estimator:` section of config/controller.yaml (src/cmpc/config/controller_file.hpp).
// The file documents where each value comes from; the defaults here are the same numbers (a test
// checks it).

namespace cmpc {

/// Complementary (Mahony-style) filter of the IMU's orientation and gyro (orientation_filter.hpp).
struct OrientationFilterParams {
  double correction_gain_per_s = 20.0;  ///< k_p: pull of the IMU quaternion on the gyro-integrated attitude
  double bias_gain_per_s2 = 5.0;        ///< k_i: integral gain of the gyro-bias estimate
  double max_gyro_bias_radps = 0.05;    ///< the bias estimate is clamped to this (per axis)
};

/// Linear Kalman filter of trunk position and velocity with the stance feet (kalman_filter.hpp).
/// Process noises are white-noise densities (variance per tick = density^2 * dt); measurement
/// noises are standard deviations of one 1 kHz sample.
struct KalmanFilterParams {
  double accel_noise_mps2_per_sqrt_hz = 0.02;   ///< velocity random walk from the accelerometer input
  double position_noise_m_per_sqrt_hz = 0.002;  ///< position model error (the dt^2/2 term, timing)
  double foot_noise_m_per_sqrt_hz = 0.01;       ///< a trusted stance foot creeping (slip, soft contact)
  double untrusted_foot_noise_m_per_sqrt_hz = 10.0;  ///< a swing foot: free to move
  double kinematic_position_noise_m = 0.002;    ///< foot position relative to the trunk (encoders)
  double kinematic_velocity_noise_mps = 0.05;   ///< trunk velocity from one stance leg (encoders, gyro)
  double untrusted_variance_scale = 1.0e6;      ///< measurement variance multiplier at zero trust
  double touchdown_ramp_s = 0.02;               ///< trust rises from 0 to 1 over this after touch-down
  double vertical_settle_s = 0.10;              ///< z trust: over this (the foot settles into the ground)
  double liftoff_ramp_s = 0.02;                 ///< and falls to 0 over this before scheduled lift-off
  double foothold_height_noise_m = 0.01;        ///< ground prior (per sample): a settled foot is as high as its last foothold
  double foothold_step_gate_m = 0.03;           ///< no prior for a stance this far off the predicted height (a step)
  double foothold_plane_tolerance_m = 0.005;    ///< footholds within this of their best-fit plane lie on a plane (a ramp)
  double slip_velocity_mps = 0.3;               ///< a stance leg whose velocity disagrees by more is slipping
  double initial_position_sigma_m = 0.01;       ///< initial standard deviations
  double initial_velocity_sigma_mps = 0.1;
  double dropped_input_accel_sigma_mps2 = 5.0;  ///< extra velocity noise on a tick without accelerometer
};

struct EstimatorParams {
  OrientationFilterParams orientation;
  KalmanFilterParams kalman;
};

}  // namespace cmpc
