#include "cmpc/config/robot_file.hpp"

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

void read_trunk(const YamlMap& t, RobotModel& r) {
  t.check_keys({"mass_kg", "size_m", "inertia_kgm2"});
  r.trunk_mass_kg = t.number_at_least("mass_kg", 0.0, true);
  r.trunk_size_m = positive_vec3(t, "size_m");
  r.trunk_inertia_kgm2 = positive_vec3(t, "inertia_kgm2");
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

void read_motor(const YamlMap& m, RobotModel& r) {
  m.check_keys({"torque_constant_Nm_per_A", "resistance_ohm", "bus_voltage_V", "motor_torque_max_Nm",
                "joint_torque_limit_Nm", "joint_velocity_limit_radps"});
  r.torque_constant_Nm_per_A = m.number_at_least("torque_constant_Nm_per_A", 0.0, true);
  r.resistance_ohm = m.number_at_least("resistance_ohm", 0.0, true);
  r.bus_voltage_V = m.number_at_least("bus_voltage_V", 0.0, true);
  r.motor_torque_max_Nm = m.number_at_least("motor_torque_max_Nm", 0.0, true);
  r.joint_torque_limit_Nm = m.number_at_least("joint_torque_limit_Nm", 0.0, true);
  r.joint_velocity_limit_radps = m.number_at_least("joint_velocity_limit_radps", 0.0, true);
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

void read_sensors(const YamlMap& s, SensorNoiseParams& n) {
  s.check_keys({"encoder_position_noise_rad", "encoder_velocity_noise_radps", "gyro_noise_radps", "gyro_bias_radps",
                "accel_noise_mps2", "accel_bias_mps2", "orientation_noise_rad"});
  n.encoder_position_noise_rad = s.number_at_least("encoder_position_noise_rad", 0.0, false);
  n.encoder_velocity_noise_radps = s.number_at_least("encoder_velocity_noise_radps", 0.0, false);
  n.gyro_noise_radps = s.number_at_least("gyro_noise_radps", 0.0, false);
  n.gyro_bias_radps = s.vec3("gyro_bias_radps");
  n.accel_noise_mps2 = s.number_at_least("accel_noise_mps2", 0.0, false);
  n.accel_bias_mps2 = s.vec3("accel_bias_mps2");
  n.orientation_noise_rad = s.number_at_least("orientation_noise_rad", 0.0, false);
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
  read_trunk(root.map("trunk"), r);
  read_leg(root.map("leg"), r);
  read_joints(root.map("joints"), r);
  read_motor(root.map("motor"), r);
  const YamlMap foot = root.map("foot");
  foot.check_keys({"radius_m", "friction"});
  r.foot_radius_m = foot.number_at_least("radius_m", 0.0, true);
  r.foot_friction = foot.number_at_least("friction", 0.0, true);
  read_stances(root.map("nominal_stance"), root.map("lying"), r);
  read_sensors(root.map("sensors"), r.sensors);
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
