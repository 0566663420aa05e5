#pragma once
// The simulated Cheetah 3: a MuJoCo model generated from the RobotModel and the terrain, the
// motor model (torque clamp and torque-speed line, src/cmpc/robot/motor_model.hpp), sensors as the
// real robot has them (encoders, IMU, with seeded noise and bias), ground truth, pushes.
// One tick() advances the 1 kHz controller period (several MuJoCo steps if timestep < 1 ms),
// holding the torques. The only place besides scenario/ that touches MuJoCo.
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cmpc/control/io.hpp"
#include "cmpc/robot/robot_model.hpp"
#include "cmpc/sim/mujoco_model.hpp"
#include "cmpc/sim/terrain.hpp"

namespace cmpc::sim {

inline constexpr double kTickPeriod_s = 0.001;  ///< controller period (1 kHz)

struct SimulationOptions {
  TerrainSpec terrain;
  bool initial_lying = true;                ///< lying (trunk on the ground) or standing
  double payload_kg = 0.0;                  ///< unmodeled mass welded to the trunk
  Vec3 payload_offset_body_m = Vec3::Zero();
  double sensor_noise_scale = 1.0;          ///< multiplies every noise std and bias (0: perfect)
  std::uint64_t seed = 1;                   ///< sensor noise RNG
};

enum class TickStatus { kOk, kDiverged };

/// Seeded sensor noise model (white noise and constant biases of SensorNoiseParams).
class SensorNoise {
 public:
  SensorNoise(const SensorNoiseParams& params, double scale, std::uint64_t seed);
  /// Adds noise and biases to exact readings, in place.
  void corrupt(SensorReadings& s);

 private:
  double gauss(double std_dev);
  SensorNoiseParams p_;
  double scale_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

class Simulation {
 public:
  /// `robot` is the true robot (with any robot_overrides applied). Throws MujocoError.
  Simulation(const RobotModel& robot, const SimulationOptions& options);

  /// Back to the initial state (options.initial_lying), time 0, no torque, no push, no warnings,
  /// the sensor noise reseeded with `seed`: the same as a new Simulation with that seed.
  void reset(std::uint64_t seed);

  double time_s() const { return data_->time; }
  const RobotModel& robot() const { return robot_; }
  const Terrain& terrain() const { return terrain_; }

  /// Encoders and IMU as the controller sees them (noisy).
  void read_sensors(SensorReadings& out);
  /// The true trunk state.
  void true_state(BodyState& out) const;
  Vec12 true_q_rad() const;
  Vec12 true_dq_radps() const;

  /// Motor model: commanded -> applied torque (returned) at the current joint speeds; held
  /// until the next call.
  const Vec12& set_torques(const Vec12& tau_cmd_Nm);
  /// External force on the trunk at point_body_m (body frame), force in the world frame; zero
  /// to release. Held until changed.
  void set_push(const Vec3& force_world_N, const Vec3& point_body_m);

  /// Advances one controller period. kDiverged when MuJoCo reports bad accelerations, the state
  /// is not finite (MuJoCo would silently reset itself) or MuJoCo raised an error (recorded in
  /// warnings()).
  TickStatus tick();

  /// True when the trunk box touches anything (terrain or debris).
  bool trunk_touches_terrain() const;
  /// True foot contacts (feet touching anything).
  std::array<bool, kNumLegs> foot_contacts() const;
  /// Height of the surface under (x, y) by casting a ray down through the terrain geoms
  /// (robot excluded); NaN when nothing is below.
  double ray_height(double x, double y) const;

  const std::vector<std::string>& warnings() const { return warnings_; }
  mjModel* model() { return model_.get(); }
  mjData* data() { return data_.get(); }

 private:
  void place_initial_state(bool lying);

  RobotModel robot_;
  Terrain terrain_;
  ModelPtr model_;
  DataPtr data_;
  SensorNoise noise_;
  SimulationOptions options_;
  int substeps_ = 1;
  int trunk_body_ = -1, trunk_geom_ = -1, imu_accel_adr_ = -1;
  std::array<int, kNumLegs> foot_geom_{};
  Vec12 tau_applied_ = Vec12::Zero();
  std::vector<std::string> warnings_;
};

}  // namespace cmpc::sim
