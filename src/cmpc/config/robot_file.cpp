#include "cmpc/config/robot_file.hpp"

#include <cmath>

#include "cmpc/config/field_table.hpp"
#include "cmpc/config/reader.hpp"

namespace cmpc {

namespace {

using config::above;
using config::at_least;
using config::closed;
using config::left_open;
using config::kOptional;
using config::Pair;

// Every section is read through a table (key, member, unit, range, doc). Sections whose keys do
// not map one to one onto RobotModel members (the leg geometry is mirrored per leg, the joint
// ranges and stances split into per-joint and per-leg values) are read into the file-shaped
// structs below, then placed by short code.
using R = RobotModel;
const config::FieldTable<R> kTop = {
    {"name", &R::name, "", {}, "robot name"},
    {"gravity_mps2", &R::gravity_mps2, "m/s^2", closed(0, 30), "gravity magnitude"},
    {"envelope", &R::envelope_file, "", {},
     "the operating envelope measured for this robot (tools/envelope.py), relative to this file: the transition "
     "guard clamps every command to it; absent: no clamp",
     kOptional},
};
const config::FieldTable<R> kTrunk = {
    {"mass_kg", &R::trunk_mass_kg, "kg", closed(0.5, 500), "trunk mass"},
    {"size_m", &R::trunk_size_m, "m", left_open(0, 3), "full box extents [x, y, z]"},
    {"inertia_kgm2", &R::trunk_inertia_kgm2, "kg m^2", left_open(0, 100), "diagonal inertia about the COM"},
    {"com_m", &R::trunk_com_body_m, "m", closed(-1, 1),
     "trunk COM from the body origin (the box centre, which the leg axes are given from)", kOptional},
};

/// `leg:` as the file holds it (the left front leg; the others mirror it).
struct LegFile {
  Vec3 abad_axis_m = Vec3::Zero();
};
const config::FieldTable<LegFile> kLegAxis = {
    {"abad_axis_m", &LegFile::abad_axis_m, "m", {}, "left front ab/ad axis origin, body frame (x > 0, y > 0)"},
};
const config::FieldTable<R> kLegLengths = {
    {"abad_link_m", &R::abad_link_m, "m", closed(0, 1), "ab/ad axis -> hip axis"},
    {"thigh_m", &R::thigh_m, "m", left_open(0, 2), "hip -> knee"},
    {"shank_m", &R::shank_m, "m", left_open(0, 2), "knee -> foot centre, along -z at q = 0"},
    {"foot_offset_m", &R::foot_offset_m, "m", closed(-0.2, 0.2),
     "foot centre from the point shank_m below the knee, shank frame (left leg; right legs mirror y)", kOptional},
};
/// One link's inertial (`leg.links.<link>`), the inertia as its diagonal.
struct InertialFile {
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();
  Vec3 inertia_kgm2 = Vec3::Zero();
};
const config::FieldTable<InertialFile> kInertial = {
    {"mass_kg", &InertialFile::mass_kg, "kg", closed(0.001, 100), "link mass"},
    {"com_m", &InertialFile::com_m, "m", {}, "centre of mass in the link frame (left leg)"},
    {"inertia_kgm2", &InertialFile::inertia_kgm2, "kg m^2", left_open(0, 10), "diagonal inertia about the COM"},
};
const config::FieldTable<R> kRotor = {
    {"mass_kg", &R::rotor_mass_kg, "kg", closed(0, 10), "rotor mass (each joint)"},
    {"inertia_spin_kgm2", &R::rotor_inertia_spin_kgm2, "kg m^2", left_open(0, 1), "inertia about the spin axis"},
    {"inertia_transverse_kgm2", &R::rotor_inertia_transverse_kgm2, "kg m^2", left_open(0, 1), "inertia across the spin axis"},
};
const config::FieldTable<R> kJoints = {
    {"gear_ratio", &R::gear_ratio, "", left_open(0, 200), "[ab/ad, hip, knee] gear ratios"},
    {"armature_kgm2", &R::armature_kgm2, "kg m^2", closed(0, 10), "[ab/ad, hip, knee] reflected rotor inertia"},
    {"damping_Nms_per_rad", &R::damping_Nms_per_rad, "N m s/rad", at_least(0), "joint viscous damping"},
    {"friction_loss_Nm", &R::friction_loss_Nm, "N m", at_least(0), "joint dry friction"},
};
/// `joints.range_rad`: [min, max] per joint (min < max).
struct JointRangeFile {
  Pair abad{}, hip{}, knee{};
  std::optional<Pair> hip_hind;
};
const config::FieldTable<JointRangeFile> kJointRange = {
    {"abad", &JointRangeFile::abad, "rad", {}, "ab/ad joint range [min, max], min < max (left legs; right legs [-max, -min])"},
    {"hip", &JointRangeFile::hip, "rad", {}, "hip joint range [min, max], min < max (front legs; all legs without hip_hind)"},
    {"knee", &JointRangeFile::knee, "rad", {}, "knee joint range [min, max], min < max"},
    {"hip_hind", &JointRangeFile::hip_hind, "rad", {}, "hind legs' hip range [min, max], min < max (absent: the hip range)"},
};
const config::FieldTable<R> kMotor = {
    {"torque_constant_Nm_per_A", &R::torque_constant_Nm_per_A, "N m/A", left_open(0, 100), "motor torque constant"},
    {"resistance_ohm", &R::resistance_ohm, "ohm", left_open(0, 1000), "winding resistance"},
    {"bus_voltage_V", &R::bus_voltage_V, "V", left_open(0, 2000), "supply voltage"},
    {"motor_torque_max_Nm", &R::motor_torque_max_Nm, "N m", left_open(0, 1000), "motor-side torque limit"},
    {"joint_torque_limit_Nm", &R::joint_torque_limit_Nm, "N m", left_open(0, 5000),
     "[ab/ad, hip, knee] joint-side torque limits, both directions"},
    {"joint_velocity_limit_radps", &R::joint_velocity_limit_radps, "rad/s", left_open(0, 500),
     "[ab/ad, hip, knee] no-load joint speeds of the torque-speed line"},
};
const config::FieldTable<R> kFoot = {
    {"radius_m", &R::foot_radius_m, "m", left_open(0, 0.2), "foot sphere radius"},
    {"friction", &R::foot_friction, "", left_open(0, 5), "foot friction coefficient"},
};
/// `nominal_stance` and `lying` as the file holds them (the left front foot; the others mirror it).
struct StanceFile {
  double foot_x_m = 0.0, foot_y_m = 0.0, foot_z_m = 0.0;
};
const config::FieldTable<R> kNominalBody = {
    {"body_height_m", &R::nominal_body_height_m, "m", left_open(0, 2), "body origin (the trunk COM unless trunk.com_m) height when standing"},
};
const config::FieldTable<StanceFile> kNominalFeet = {
    {"foot_x_m", &StanceFile::foot_x_m, "m", closed(0, 2), "|x| of the feet in the body frame when standing"},
    {"foot_y_m", &StanceFile::foot_y_m, "m", closed(0, 2), "|y| of the feet in the body frame"},
};
const config::FieldTable<R> kLyingBody = {
    {"trunk_height_m", &R::lying_trunk_height_m, "m", left_open(0, 2), "body origin height when lying"},
};
const config::FieldTable<StanceFile> kLyingFeet = {
    {"foot_z_m", &StanceFile::foot_z_m, "m", {}, "foot z in the body frame when lying"},
};
using N = SensorNoiseParams;
const config::FieldTable<N> kSensors = {
    {"encoder_position_noise_rad", &N::encoder_position_noise_rad, "rad", at_least(0), "white noise, std dev"},
    {"encoder_velocity_noise_radps", &N::encoder_velocity_noise_radps, "rad/s", at_least(0), "white noise"},
    {"gyro_noise_radps", &N::gyro_noise_radps, "rad/s", at_least(0), "white noise"},
    {"gyro_bias_radps", &N::gyro_bias_radps, "rad/s", {}, "constant bias"},
    {"accel_noise_mps2", &N::accel_noise_mps2, "m/s^2", at_least(0), "white noise"},
    {"accel_bias_mps2", &N::accel_bias_mps2, "m/s^2", {}, "constant bias"},
    {"orientation_noise_rad", &N::orientation_noise_rad, "rad", at_least(0), "white noise of the IMU attitude"},
};
using P = SimulationParams;
constexpr const char* kCones[] = {"elliptic", "pyramidal"};
constexpr const char* kSolvers[] = {"Newton", "CG", "PGS"};
const config::FieldTable<P> kSimulation = {
    {"timestep_s", &P::timestep_s, "s", config::Range{0.0, 0.001, true, false},
     "MuJoCo step, at most the controller tick"},
    {"cone",
     config::Choice<P>{{kCones[0], kCones[1]}, [](P& p, std::size_t i) { p.cone = kCones[i]; }, "friction cone"}, "",
     {}, "MuJoCo friction cone", kOptional},
    {"solver",
     config::Choice<P>{{kSolvers[0], kSolvers[1], kSolvers[2]}, [](P& p, std::size_t i) { p.solver = kSolvers[i]; },
                       "solver"},
     "", {}, "MuJoCo constraint solver", kOptional},
    {"iterations", &P::iterations, "", {}, "solver iterations", kOptional},
    {"nconmax", &P::nconmax, "", {}, "contact buffer size", kOptional},
    {"njmax", &P::njmax, "", {}, "constraint buffer size", kOptional},
};

/// `vendor` as the file holds it (leg indices as numbers).
struct VendorFile {
  std::string name;
  std::array<double, 4> leg_of_slot{};
  Vec3 joint_sign = Vec3::Ones();
  Vec3 joint_offset_rad = Vec3::Zero();
};
const config::FieldTable<VendorFile> kVendor = {
    {"name", &VendorFile::name, "", {}, "whose joint convention (the SDK or code base)"},
    {"leg_of_slot", &VendorFile::leg_of_slot, "", closed(0, 3),
     "our leg (0 FR, 1 FL, 2 HR, 3 HL) in each of the vendor's four leg slots: a permutation of 0..3"},
    {"joint_sign", &VendorFile::joint_sign, "", closed(-1, 1),
     "[ab/ad, hip, knee]: +1 or -1, vendor angle = sign x ours + offset"},
    {"joint_offset_rad", &VendorFile::joint_offset_rad, "rad", {}, "[ab/ad, hip, knee] vendor angle at our q = 0",
     kOptional},
};

/// The keys of several tables read from one section.
template <class... T>
std::vector<std::string> keys_of_all(const T&... tables) {
  std::vector<std::string> keys;
  for (const std::vector<std::string>& k : {config::keys_of(tables)...}) keys.insert(keys.end(), k.begin(), k.end());
  return keys;
}

template <class S>
void read_section(const YamlMap& m, const config::FieldTable<S>& table, S& out) {
  m.check_keys(config::keys_of(table));
  config::read_fields(m, table, out);
}

Inertial read_inertial(const YamlMap& m) {
  InertialFile f;
  read_section(m, kInertial, f);
  Inertial in;
  in.mass_kg = f.mass_kg;
  in.com_m = f.com_m;
  in.inertia_kgm2 = f.inertia_kgm2.asDiagonal();
  return in;
}

void read_leg(const YamlMap& l, RobotModel& r) {
  std::vector<std::string> keys = keys_of_all(kLegAxis, kLegLengths);
  keys.insert(keys.end(), {"links", "rotor"});
  l.check_keys(keys);
  LegFile leg_file;
  config::read_fields(l, kLegAxis, leg_file);
  const Vec3& abad = leg_file.abad_axis_m;
  if (abad.x() <= 0.0 || abad.y() <= 0.0) l.fail("abad_axis_m", "expected |x| > 0 and y > 0 (left leg)");
  for (int leg = 0; leg < kNumLegs; ++leg)
    r.p_abad_body_m[leg] = Vec3(leg_front_sign(leg) * abad.x(), leg_side_sign(leg) * abad.y(), abad.z());
  config::read_fields(l, kLegLengths, r);
  const YamlMap links = l.map("links");
  links.check_keys({"abad", "thigh", "shank"});
  r.link_left[kAbad] = read_inertial(links.map("abad"));
  r.link_left[kHip] = read_inertial(links.map("thigh"));
  r.link_left[kKnee] = read_inertial(links.map("shank"));
  read_section(l.map("rotor"), kRotor, r);
}

void read_joints(const YamlMap& j, RobotModel& r) {
  std::vector<std::string> keys = config::keys_of(kJoints);
  keys.emplace_back("range_rad");
  j.check_keys(keys);
  config::read_fields(j, kJoints, r);
  const YamlMap range = j.map("range_rad");
  JointRangeFile f;
  read_section(range, kJointRange, f);
  const Pair hip_hind = f.hip_hind.value_or(f.hip);
  const Pair limits[4] = {f.abad, f.hip, f.knee, hip_hind};
  for (int k = 0; k < 4; ++k)
    if (!(limits[k][0] < limits[k][1])) range.fail(kJointRange[k].key, "expected [min, max] with min < max");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool left = leg_side_sign(leg) > 0, front = leg_front_sign(leg) > 0;
    const Pair& abad = f.abad;
    const Pair& hip = front ? f.hip : hip_hind;
    r.q_min_rad[leg] = Vec3(left ? abad[0] : -abad[1], hip[0], f.knee[0]);
    r.q_max_rad[leg] = Vec3(left ? abad[1] : -abad[0], hip[1], f.knee[1]);
  }
}

void read_vendor(const YamlMap& v, RobotModel& r) {
  VendorFile f;
  read_section(v, kVendor, f);
  VendorJointMap& m = r.vendor;
  m.name = f.name;
  for (int s = 0; s < kNumLegs; ++s) {
    if (f.leg_of_slot[s] != std::floor(f.leg_of_slot[s])) v.fail("leg_of_slot", "expected whole numbers 0..3");
    m.leg_of_slot[s] = static_cast<int>(f.leg_of_slot[s]);
  }
  m.sign = f.joint_sign;
  m.offset_rad = f.joint_offset_rad;
  if (!is_valid(m)) {
    for (int j = 0; j < kJointsPerLeg; ++j)
      if (std::abs(m.sign[j]) != 1.0) v.fail("joint_sign", "expected each sign +1 or -1");
    v.fail("leg_of_slot", "expected a permutation of 0, 1, 2, 3 (each leg once)");
  }
}

void read_stances(const YamlMap& nominal, const YamlMap& lying, RobotModel& r) {
  StanceFile f;
  nominal.check_keys(keys_of_all(kNominalBody, kNominalFeet));
  config::read_fields(nominal, kNominalBody, r);
  config::read_fields(nominal, kNominalFeet, f);
  lying.check_keys(keys_of_all(kLyingBody, kLyingFeet));
  config::read_fields(lying, kLyingBody, r);
  config::read_fields(lying, kLyingFeet, f);
  const double z = -(r.nominal_body_height_m - r.foot_radius_m);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double sx = leg_front_sign(leg), sy = leg_side_sign(leg);
    r.p_foot_nominal_body_m[leg] = Vec3(sx * f.foot_x_m, sy * f.foot_y_m, z);
    r.p_foot_lying_body_m[leg] = Vec3(sx * f.foot_x_m, sy * f.foot_y_m, f.foot_z_m);
  }
}

RobotModel load_robot_model_checked(const std::string& yaml_path) {
  const YamlMap root(load_yaml_file(yaml_path), yaml_path, "");
  std::vector<std::string> keys = config::keys_of(kTop);
  keys.insert(keys.end(),
              {"trunk", "leg", "joints", "motor", "foot", "nominal_stance", "lying", "sensors", "simulation", "vendor", "controller"});
  root.check_keys(keys);
  RobotModel r;
  r.source_path = yaml_path;
  config::read_fields(root, kTop, r);
  if (!r.envelope_file.empty() && r.envelope_file.front() != '/') {
    const std::size_t slash = yaml_path.find_last_of('/');
    if (slash != std::string::npos) r.envelope_file = yaml_path.substr(0, slash + 1) + r.envelope_file;
  }
  read_section(root.map("trunk"), kTrunk, r);
  read_leg(root.map("leg"), r);
  read_joints(root.map("joints"), r);
  read_section(root.map("motor"), kMotor, r);
  read_section(root.map("foot"), kFoot, r);
  read_stances(root.map("nominal_stance"), root.map("lying"), r);
  read_section(root.map("sensors"), kSensors, r.sensors);
  if (root.has("simulation")) read_section(root.map("simulation"), kSimulation, r.simulation);
  if (root.has("vendor")) read_vendor(root.map("vendor"), r);  // absent: ours (the identity)
  // checked against config/controller.yaml's keys when a controller is built (load_controller_config)
  if (root.has("controller")) flatten_settings(root.map("controller").node(), "controller", yaml_path, r.controller_settings);
  for (int leg = 0; leg < kNumLegs; ++leg) r.link_inertial[leg] = leg_link_inertials(r, leg);
  return r;
}

}  // namespace

std::vector<config::FieldDoc> robot_field_docs() {
  std::vector<config::FieldDoc> d;
  config::document_fields(kTop, "", d);
  config::document_fields(kTrunk, "trunk", d);
  config::document_fields(kLegAxis, "leg", d);
  config::document_fields(kLegLengths, "leg", d);
  for (const char* link : {"abad", "thigh", "shank"}) config::document_fields(kInertial, std::string("leg.links.") + link, d);
  config::document_fields(kRotor, "leg.rotor", d);
  config::document_fields(kJoints, "joints", d);
  config::document_fields(kJointRange, "joints.range_rad", d);
  config::document_fields(kMotor, "motor", d);
  config::document_fields(kFoot, "foot", d);
  config::document_fields(kNominalBody, "nominal_stance", d);
  config::document_fields(kNominalFeet, "nominal_stance", d);
  config::document_fields(kLyingBody, "lying", d);
  config::document_fields(kLyingFeet, "lying", d);
  config::document_fields(kSensors, "sensors", d);
  config::document_fields(kSimulation, "simulation", d);
  config::document_fields(kVendor, "vendor", d);
  d.push_back({"controller.<key>", "a value of that key (optional)", "",
               "this robot's value of a key of config/controller.yaml (dotted, as `cmpc config` lists them): what must "
               "differ with the robot's size; a scenario's controller_overrides still win"});
  return d;
}

RobotModel load_robot_model(const std::string& yaml_path) {
  try {
    return load_robot_model_checked(yaml_path);
  } catch (const YAML::Exception& e) {
    throw yaml_error_from(e, yaml_path);  // a reader that missed a check: still bad input, in this file
  }
}

}  // namespace cmpc
