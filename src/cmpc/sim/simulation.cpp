#include "cmpc/sim/simulation.hpp"

#include <cmath>
#include <stdexcept>

#include "cmpc/math/rotation.hpp"
#include "cmpc/robot/leg_model.hpp"
#include "cmpc/robot/motor_model.hpp"
#include "cmpc/sim/mjcf_builder.hpp"

namespace cmpc::sim {

namespace {

constexpr int kRootQpos = 0;    // the trunk's free joint comes first (mjcf_builder.hpp)
constexpr int kJointQpos = 7;
constexpr int kJointQvel = 6;

std::string build_xml(const RobotModel& robot, const Terrain& terrain, const SimulationOptions& o) {
  MjcfOptions m;
  m.payload_kg = o.payload_kg;
  m.payload_offset_body_m = o.payload_offset_body_m;
  m.ground_friction = o.terrain.friction;
  m.torque_limit_Nm = robot.joint_torque_limit_Nm;  // per joint type
  m.asset_xml = terrain.asset_xml();
  m.world_xml = terrain.world_xml();
  return build_mjcf(robot, m);
}

void fill_heightfields(mjModel* m, const Terrain& terrain) {
  const auto& patches = terrain.rough_patches();
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const int id = require_id(m, mjOBJ_HFIELD, Terrain::hfield_name(static_cast<int>(i)));
    const RoughPatch& p = patches[i];
    if (m->hfield_nrow[id] != p.nrow || m->hfield_ncol[id] != p.ncol) throw MujocoError("heightfield size mismatch");
    float* dst = m->hfield_data + m->hfield_adr[id];
    for (std::size_t k = 0; k < p.data.size(); ++k) dst[k] = p.data[k];
  }
}

}  // namespace

SensorNoise::SensorNoise(const SensorNoiseParams& params, double scale, std::uint64_t seed)
    : p_(params), scale_(scale), rng_(seed) {}

double SensorNoise::gauss(double std_dev) { return std_dev * scale_ * normal_(rng_); }

void SensorNoise::corrupt(SensorReadings& s) {
  for (int i = 0; i < kNumJoints; ++i) {
    s.q_rad[i] += gauss(p_.encoder_position_noise_rad);
    s.dq_radps[i] += gauss(p_.encoder_velocity_noise_radps);
  }
  for (int k = 0; k < 3; ++k) {
    s.gyro_body_radps[k] += scale_ * p_.gyro_bias_radps[k] + gauss(p_.gyro_noise_radps);
    s.accel_body_mps2[k] += scale_ * p_.accel_bias_mps2[k] + gauss(p_.accel_noise_mps2);
  }
  const Vec3 tilt(gauss(p_.orientation_noise_rad), gauss(p_.orientation_noise_rad), gauss(p_.orientation_noise_rad));
  if (tilt.norm() > 0.0)
    s.imu_quat_body_to_world = (s.imu_quat_body_to_world * Quat(Eigen::AngleAxisd(tilt.norm(), tilt.normalized())))
                                   .normalized();
}

Simulation::Simulation(const RobotModel& robot, const SimulationOptions& options)
    : robot_(robot),
      terrain_(options.terrain),
      model_(load_model_from_xml(build_xml(robot, terrain_, options))),
      data_(mj_makeData(model_.get())),
      noise_(robot.sensors, options.sensor_noise_scale, options.seed),
      options_(options) {
  fill_heightfields(model_.get(), terrain_);
  substeps_ = static_cast<int>(std::lround(kTickPeriod_s / model_->opt.timestep));
  if (substeps_ < 1 || std::abs(substeps_ * model_->opt.timestep - kTickPeriod_s) > 1e-12)
    throw MujocoError("the timestep must divide the 1 ms controller period");
  trunk_body_ = require_id(model_.get(), mjOBJ_BODY, "trunk");
  trunk_geom_ = require_id(model_.get(), mjOBJ_GEOM, "trunk");
  const int accel = require_id(model_.get(), mjOBJ_SENSOR, "imu_accel");
  imu_accel_adr_ = model_->sensor_adr[accel];
  for (int leg = 0; leg < kNumLegs; ++leg)
    foot_geom_[leg] = require_id(model_.get(), mjOBJ_GEOM, std::string(kLegPrefix[leg]) + "_foot");
  place_initial_state(options.initial_lying);
}

void Simulation::reset(std::uint64_t seed) {
  noise_ = SensorNoise(robot_.sensors, options_.sensor_noise_scale, seed);
  tau_applied_.setZero();
  warnings_.clear();
  take_mujoco_warnings();  // this thread's warnings so far belong to the run before the reset
  place_initial_state(options_.initial_lying);  // mj_resetData: zero time, controls and applied forces
}

void Simulation::place_initial_state(bool lying) {
  mj_resetData(model_.get(), data_.get());
  const double ground = terrain_.height(0.0, 0.0);
  const double z = lying ? robot_.lying_trunk_height_m : robot_.nominal_body_height_m;
  mjtNum* qpos = data_->qpos;
  qpos[kRootQpos + 0] = 0.0;
  qpos[kRootQpos + 1] = 0.0;
  qpos[kRootQpos + 2] = ground + z;
  qpos[kRootQpos + 3] = 1.0;
  qpos[kRootQpos + 4] = qpos[kRootQpos + 5] = qpos[kRootQpos + 6] = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 q;
    inverse_kinematics(robot_, leg, lying ? robot_.p_foot_lying_body_m[leg] : robot_.p_foot_nominal_body_m[leg], q);
    for (int j = 0; j < kJointsPerLeg; ++j) qpos[kJointQpos + joint_index(leg, j)] = q[j];
  }
  mj_forward(model_.get(), data_.get());
}

void Simulation::read_sensors(SensorReadings& s) {
  s.t_s = data_->time;
  for (int i = 0; i < kNumJoints; ++i) {
    s.q_rad[i] = data_->qpos[kJointQpos + i];
    s.dq_radps[i] = data_->qvel[kJointQvel + i];
  }
  const mjtNum* q = data_->qpos + kRootQpos + 3;
  s.imu_quat_body_to_world = Quat(q[0], q[1], q[2], q[3]).normalized();
  s.gyro_body_radps = Vec3(data_->qvel[3], data_->qvel[4], data_->qvel[5]);  // free joint: body frame
  // accelerometer: specific force at the IMU site, from the last step's acceleration (1 step old)
  const mjtNum* a = data_->sensordata + imu_accel_adr_;
  s.accel_body_mps2 = Vec3(a[0], a[1], a[2]);
  s.imu_valid = true;
  noise_.corrupt(s);
}

void Simulation::true_state(BodyState& b) const {
  const mjtNum* q = data_->qpos + kRootQpos;
  b.p_world_m = Vec3(q[0], q[1], q[2]);
  const Quat quat = Quat(q[3], q[4], q[5], q[6]).normalized();
  b.R_body_to_world = quat.toRotationMatrix();
  b.rpy_rad = rpy_from_rotation(b.R_body_to_world);
  b.v_world_mps = Vec3(data_->qvel[0], data_->qvel[1], data_->qvel[2]);
  b.omega_world_radps = b.R_body_to_world * Vec3(data_->qvel[3], data_->qvel[4], data_->qvel[5]);
}

Vec12 Simulation::true_q_rad() const { return Eigen::Map<const Vec12>(data_->qpos + kJointQpos); }
Vec12 Simulation::true_dq_radps() const { return Eigen::Map<const Vec12>(data_->qvel + kJointQvel); }

const Vec12& Simulation::set_torques(const Vec12& tau_cmd_Nm) {
  tau_applied_ = limit_joint_torques(robot_, tau_cmd_Nm, true_dq_radps());
  for (int i = 0; i < kNumJoints; ++i) data_->ctrl[i] = tau_applied_[i];
  return tau_applied_;
}

void Simulation::set_push(const Vec3& force_world_N, const Vec3& point_body_m) {
  const mjtNum* q = data_->qpos + kRootQpos + 3;
  const Vec3 r_world = Quat(q[0], q[1], q[2], q[3]).normalized() * point_body_m;
  const Vec3 torque = r_world.cross(force_world_N);  // about the trunk COM (the body origin)
  mjtNum* x = data_->xfrc_applied + 6 * trunk_body_;
  for (int k = 0; k < 3; ++k) {
    x[k] = force_world_N[k];
    x[3 + k] = torque[k];
  }
}

TickStatus Simulation::tick() {
  for (int k = 0; k < substeps_; ++k) {
    try {
      mj_step(model_.get(), data_.get());
    } catch (const MujocoError& e) {  // an error inside the step: the state is not to be trusted
      if (warnings_.size() < 20) warnings_.push_back(e.what());
      return TickStatus::kDiverged;
    }
    const bool bad = data_->warning[mjWARN_BADQACC].number > 0 || data_->warning[mjWARN_BADQVEL].number > 0 ||
                     data_->warning[mjWARN_BADQPOS].number > 0;
    for (const std::string& w : take_mujoco_warnings())
      if (warnings_.size() < 20) warnings_.push_back(w);
    if (bad || !std::isfinite(data_->qpos[2]) || !std::isfinite(data_->qvel[0])) return TickStatus::kDiverged;
  }
  return TickStatus::kOk;
}

bool Simulation::trunk_touches_terrain() const {
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if ((c.geom1 == trunk_geom_ || c.geom2 == trunk_geom_) && c.dist < 1e-3) return true;
  }
  return false;
}

std::array<bool, kNumLegs> Simulation::foot_contacts() const {
  std::array<bool, kNumLegs> out{};
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.dist > 1e-3) continue;
    for (int leg = 0; leg < kNumLegs; ++leg)
      if (c.geom1 == foot_geom_[leg] || c.geom2 == foot_geom_[leg]) out[leg] = true;
  }
  return out;
}

double Simulation::ray_height(double x, double y) const {
  const mjtNum start[3] = {x, y, 50.0}, dir[3] = {0.0, 0.0, -1.0};
  const mjtByte groups[mjNGROUP] = {1, 0, 0, 0, 0, 0};  // terrain geoms are group 0
  int geom = -1;
  const mjtNum dist = mj_ray(model_.get(), data_.get(), start, dir, groups, 1, -1, &geom);
  return dist < 0 ? std::nan("") : 50.0 - dist;
}

}  // namespace cmpc::sim
