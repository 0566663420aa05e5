#include "cmpc/config/robot_file.hpp"

#include "cmpc/config/field_table.hpp"
#include "cmpc/config/reader.hpp"

namespace cmpc {

namespace {

Inertial read_inertial(const YamlMap& m) {
  m.check_keys({"mass_kg", "com_m", "inertia_kgm2"});
  Inertial in;
  in.mass_kg = m.number_at_least("mass_kg", 0.0, true);
  in.com_m = m.vec3("com_m");
  const Vec3 I = m.vec3("inertia_kgm2");
  if ((I.array() <= 0.0).any()) m.fail("inertia_kgm2", "expected three positive numbers");
  in.inertia_kgm2 = I.asDiagonal();
  return in;
}

Vec3 positive_vec3(const YamlMap& m, const std::string& key) {
  const Vec3 v = m.vec3(key);
  if ((v.array() <= 0.0).any()) m.fail(key, "expected three positive numbers");
  return v;
}

// The sections whose keys map one to one onto members (the rest derive geometry: read by hand).
using R = RobotModel;
const config::FieldTable<R> kTrunk = {
    {"mass_kg", &R::trunk_mass_kg, "kg", config::above(0), "trunk mass"},
    {"size_m", &R::trunk_size_m, "m", config::above(0), "full box extents [x, y, z]"},
    {"inertia_kgm2", &R::trunk_inertia_kgm2, "kg m^2", config::above(0), "diagonal inertia about the COM"},
};
const config::FieldTable<R> kMotor = {
    {"torque_constant_Nm_per_A", &R::torque_constant_Nm_per_A, "N m/A", config::above(0), "motor torque constant"},
    {"resistance_ohm", &R::resistance_ohm, "ohm", config::above(0), "winding resistance"},
    {"bus_voltage_V", &R::bus_voltage_V, "V", config::above(0), "supply voltage"},
    {"motor_torque_max_Nm", &R::motor_torque_max_Nm, "N m", config::above(0), "motor-side torque limit"},
    {"joint_torque_limit_Nm", &R::joint_torque_limit_Nm, "N m", config::above(0), "joint-side torque limit"},
    {"joint_velocity_limit_radps", &R::joint_velocity_limit_radps, "rad/s", config::above(0), "joint speed limit"},
};
const config::FieldTable<R> kFoot = {
    {"radius_m", &R::foot_radius_m, "m", config::above(0), "foot sphere radius"},
    {"friction", &R::foot_friction, "", config::above(0), "foot friction coefficient"},
};
using N = SensorNoiseParams;
const config::FieldTable<N> kSensors = {
    {"encoder_position_noise_rad", &N::encoder_position_noise_rad, "rad", config::at_least(0), "white noise, std dev"},
    {"encoder_velocity_noise_radps", &N::encoder_velocity_noise_radps, "rad/s", config::at_least(0), "white noise"},
    {"gyro_noise_radps", &N::gyro_noise_radps, "rad/s", config::at_least(0), "white noise"},
    {"gyro_bias_radps", &N::gyro_bias_radps, "rad/s", {}, "constant bias"},
    {"accel_noise_mps2", &N::accel_noise_mps2, "m/s^2", config::at_least(0), "white noise"},
    {"accel_bias_mps2", &N::accel_bias_mps2, "m/s^2", {}, "constant bias"},
    {"orientation_noise_rad", &N::orientation_noise_rad, "rad", config::at_least(0), "white noise of the IMU attitude"},
};

template <class S>
void read_section(const YamlMap& m, const config::FieldTable<S>& table, S& out) {
  m.check_keys(config::keys_of(table));
  config::read_fields(m, table, out);
}

void read_leg(const YamlMap& l, RobotModel& r) {
  l.check_keys({"abad_axis_m", "abad_link_m", "thigh_m", "shank_m", "links", "rotor"});
  const Vec3 abad = l.vec3("abad_axis_m");
  if (abad.x() <= 0.0 || abad.y() <= 0.0) l.fail("abad_axis_m", "expected |x| > 0 and y > 0 (left leg)");
  for (int leg = 0; leg < kNumLegs; ++leg)
    r.p_abad_body_m[leg] = Vec3(leg_front_sign(leg) * abad.x(), leg_side_sign(leg) * abad.y(), abad.z());
  r.abad_link_m = l.number_at_least("abad_link_m", 0.0, false);
  r.thigh_m = l.number_at_least("thigh_m", 0.0, true);
  r.shank_m = l.number_at_least("shank_m", 0.0, true);
  const YamlMap links = l.map("links");
  links.check_keys({"abad", "thigh", "shank"});
  r.link_left[kAbad] = read_inertial(links.map("abad"));
  r.link_left[kHip] = read_inertial(links.map("thigh"));
  r.link_left[kKnee] = read_inertial(links.map("shank"));
  const YamlMap rotor = l.map("rotor");
  rotor.check_keys({"mass_kg", "inertia_spin_kgm2", "inertia_transverse_kgm2"});
  r.rotor_mass_kg = rotor.number_at_least("mass_kg", 0.0, false);
  r.rotor_inertia_spin_kgm2 = rotor.number_at_least("inertia_spin_kgm2", 0.0, true);
  r.rotor_inertia_transverse_kgm2 = rotor.number_at_least("inertia_transverse_kgm2", 0.0, true);
}

void read_joints(const YamlMap& j, RobotModel& r) {
  j.check_keys({"gear_ratio", "armature_kgm2", "damping_Nms_per_rad", "friction_loss_Nm", "range_rad"});
  r.gear_ratio = positive_vec3(j, "gear_ratio");
  r.armature_kgm2 = j.vec3("armature_kgm2");
  if ((r.armature_kgm2.array() < 0.0).any()) j.fail("armature_kgm2", "expected three numbers >= 0");
  r.damping_Nms_per_rad = j.number_at_least("damping_Nms_per_rad", 0.0, false);
  r.friction_loss_Nm = j.number_at_least("friction_loss_Nm", 0.0, false);
  const YamlMap range = j.map("range_rad");
  range.check_keys({"abad", "hip", "knee"});
  const char* names[3] = {"abad", "hip", "knee"};
  for (int k = 0; k < 3; ++k) {
    const std::vector<double> lim = range.numbers(names[k], 2);
    if (!(lim[0] < lim[1])) range.fail(names[k], "expected [min, max] with min < max");
    r.q_min_rad[k] = lim[0];
    r.q_max_rad[k] = lim[1];
  }
}

void read_stances(const YamlMap& nominal, const YamlMap& lying, RobotModel& r) {
  nominal.check_keys({"body_height_m", "foot_x_m", "foot_y_m"});
  r.nominal_body_height_m = nominal.number_at_least("body_height_m", 0.0, true);
  const double fx = nominal.number_at_least("foot_x_m", 0.0, false);
  const double fy = nominal.number_at_least("foot_y_m", 0.0, false);
  const double z = -(r.nominal_body_height_m - r.foot_radius_m);
  lying.check_keys({"trunk_height_m", "foot_z_m"});
  r.lying_trunk_height_m = lying.number_at_least("trunk_height_m", 0.0, true);
  const double lz = lying.number("foot_z_m");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double sx = leg_front_sign(leg), sy = leg_side_sign(leg);
    r.p_foot_nominal_body_m[leg] = Vec3(sx * fx, sy * fy, z);
    r.p_foot_lying_body_m[leg] = Vec3(sx * fx, sy * fy, lz);
  }
}

void read_simulation(const YamlMap& s, SimulationParams& p) {
  s.check_keys({"timestep_s", "cone", "solver", "iterations", "nconmax", "njmax"});
  p.timestep_s = s.number_at_least("timestep_s", 0.0, true);
  if (p.timestep_s > 0.001) s.fail("timestep_s", "expected at most 0.001 (the controller tick)");
  p.cone = s.string("cone", p.cone);
  if (p.cone != "elliptic" && p.cone != "pyramidal") s.fail("cone", "expected elliptic or pyramidal");
  p.solver = s.string("solver", p.solver);
  if (p.solver != "Newton" && p.solver != "CG" && p.solver != "PGS") s.fail("solver", "expected Newton, CG or PGS");
  p.iterations = s.integer("iterations", p.iterations);
  p.nconmax = s.integer("nconmax", p.nconmax);
  p.njmax = s.integer("njmax", p.njmax);
}

RobotModel load_robot_model_checked(const std::string& yaml_path) {
  const YamlMap root(load_yaml_file(yaml_path), yaml_path, "");
  root.check_keys({"name", "gravity_mps2", "trunk", "leg", "joints", "motor", "foot", "nominal_stance", "lying",
                   "sensors", "simulation"});
  RobotModel r;
  r.source_path = yaml_path;
  r.name = root.string("name");
  r.gravity_mps2 = root.number_at_least("gravity_mps2", 0.0, false);
  read_section(root.map("trunk"), kTrunk, r);
  read_leg(root.map("leg"), r);
  read_joints(root.map("joints"), r);
  read_section(root.map("motor"), kMotor, r);
  read_section(root.map("foot"), kFoot, r);
  read_stances(root.map("nominal_stance"), root.map("lying"), r);
  read_section(root.map("sensors"), kSensors, r.sensors);
  if (root.has("simulation")) read_simulation(root.map("simulation"), r.simulation);
  for (int leg = 0; leg < kNumLegs; ++leg) r.link_inertial[leg] = leg_link_inertials(r, leg);
  return r;
}

}  // namespace

RobotModel load_robot_model(const std::string& yaml_path) {
  try {
    return load_robot_model_checked(yaml_path);
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, yaml_path);  // a reader that missed a check: still bad input, in this file
  }
}

}  // namespace cmpc
