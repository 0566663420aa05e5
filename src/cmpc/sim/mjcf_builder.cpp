#include "cmpc/sim/mjcf_builder.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace cmpc::sim {

std::string mjcf_number(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x == 0.0 ? 0.0 : x);
  return buf;
}

std::string mjcf_vec(const Vec3& v) {
  return mjcf_number(v.x()) + " " + mjcf_number(v.y()) + " " + mjcf_number(v.z());
}

namespace {

std::string inertial_xml(const Inertial& in) {
  const Mat3& I = in.inertia_kgm2;
  std::ostringstream s;
  s << "<inertial pos=\"" << mjcf_vec(in.com_m) << "\" mass=\"" << mjcf_number(in.mass_kg) << "\" fullinertia=\""
    << mjcf_number(I(0, 0)) << " " << mjcf_number(I(1, 1)) << " " << mjcf_number(I(2, 2)) << " "
    << mjcf_number(I(0, 1)) << " " << mjcf_number(I(0, 2)) << " " << mjcf_number(I(1, 2)) << "\"/>";
  return s.str();
}

std::string rotor_body(const RobotModel& r, const std::string& name, const Vec3& pos, int spin_axis) {
  Inertial rotor;
  rotor.mass_kg = r.rotor_mass_kg;
  Vec3 diag = Vec3::Constant(r.rotor_inertia_transverse_kgm2);
  diag[spin_axis] = r.rotor_inertia_spin_kgm2;
  rotor.inertia_kgm2 = diag.asDiagonal();
  return "<body name=\"" + name + "\" pos=\"" + mjcf_vec(pos) + "\">" + inertial_xml(rotor) + "</body>\n";
}

std::string joint_xml(const RobotModel& r, const std::string& name, int leg, int j) {
  const Vec3 axis = j == kAbad ? Vec3::UnitX() : Vec3(-Vec3::UnitY());
  std::ostringstream s;
  s << "<joint name=\"" << name << "\" type=\"hinge\" axis=\"" << mjcf_vec(axis) << "\" range=\""
    << mjcf_number(r.q_min_rad[leg][j]) << " " << mjcf_number(r.q_max_rad[leg][j]) << "\" armature=\""
    << mjcf_number(r.armature_kgm2[j]) << "\" damping=\"" << mjcf_number(r.damping_Nms_per_rad)
    << "\" frictionloss=\"" << mjcf_number(r.friction_loss_Nm) << "\"/>";
  return s.str();
}

std::string leg_xml(const RobotModel& r, int leg, double foot_friction) {
  const std::string L = kLegPrefix[leg];
  const double side = leg_side_sign(leg);
  const Vec3 hip(0.0, side * r.abad_link_m, 0.0);
  const std::string foot = mjcf_vec(foot_from_knee_m(r, leg));
  // link inertials without rotors, mirrored for right legs (rotors are separate bodies here)
  auto link = [&](int j) { return side > 0 ? r.link_left[j] : mirror_y(r.link_left[j]); };
  std::ostringstream s;
  s << rotor_body(r, L + "_abad_rotor", r.p_abad_body_m[leg], 0);
  s << "<body name=\"" << L << "_abad\" pos=\"" << mjcf_vec(r.p_abad_body_m[leg]) << "\">\n"
    << joint_xml(r, L + "_abad", leg, kAbad) << inertial_xml(link(kAbad)) << "\n"
    << "<geom class=\"visual\" type=\"cylinder\" size=\"0.05 0.03\" pos=\"" << mjcf_vec(hip) << "\" zaxis=\"0 1 0\"/>\n"
    << rotor_body(r, L + "_hip_rotor", hip, 1) << rotor_body(r, L + "_knee_rotor", hip, 1)
    << "<body name=\"" << L << "_thigh\" pos=\"" << mjcf_vec(hip) << "\">\n"
    << joint_xml(r, L + "_hip", leg, kHip) << inertial_xml(link(kHip)) << "\n"
    << "<geom class=\"visual\" type=\"capsule\" size=\"0.025\" fromto=\"0 0 0 0 0 " << mjcf_number(-r.thigh_m)
    << "\"/>\n"
    << "<body name=\"" << L << "_shank\" pos=\"0 0 " << mjcf_number(-r.thigh_m) << "\">\n"
    << joint_xml(r, L + "_knee", leg, kKnee) << inertial_xml(link(kKnee)) << "\n"
    << "<geom class=\"visual\" type=\"capsule\" size=\"0.018\" fromto=\"0 0 0 0 0 " << mjcf_number(-r.shank_m)
    << "\"/>\n"
    << "<geom name=\"" << L << "_foot\" class=\"robot_collision\" contype=\"3\" type=\"sphere\" size=\""
    << mjcf_number(r.foot_radius_m) << "\" pos=\"" << foot << "\" friction=\""
    << mjcf_number(foot_friction) << " 0.005 0.0001\"/>\n"
    << "<site name=\"" << L << "_foot\" pos=\"" << foot << "\" size=\"0.005\"/>\n"
    << "</body>\n</body>\n</body>\n";
  return s.str();
}

std::string payload_xml(const MjcfOptions& o) {
  if (o.payload_kg <= 0.0) return "";
  const double a = 0.1;  // a 0.2 m cube of the given mass
  Inertial p;
  p.mass_kg = o.payload_kg;
  p.inertia_kgm2 = Mat3::Identity() * (o.payload_kg * (2.0 * a * a) / 3.0);
  return "<body name=\"payload\" pos=\"" + mjcf_vec(o.payload_offset_body_m) + "\">" + inertial_xml(p) +
         "<geom class=\"visual\" type=\"box\" size=\"0.1 0.1 0.1\" rgba=\"0.8 0.6 0.2 0.5\"/></body>\n";
}

std::string trunk_xml(const RobotModel& r, const MjcfOptions& o, double foot_friction) {
  const Quat& q = o.trunk_quat;
  Inertial trunk;
  trunk.mass_kg = r.trunk_mass_kg;
  trunk.com_m = r.trunk_com_body_m;
  trunk.inertia_kgm2 = r.trunk_inertia_kgm2.asDiagonal();
  std::ostringstream s;
  s << "<body name=\"trunk\" pos=\"" << mjcf_vec(o.trunk_pos_m) << "\" quat=\"" << mjcf_number(q.w()) << " "
    << mjcf_number(q.x()) << " " << mjcf_number(q.y()) << " " << mjcf_number(q.z()) << "\">\n";
  if (!o.fixed_base) s << "<freejoint name=\"root\"/>\n";
  s << inertial_xml(trunk) << "\n"
    << "<geom name=\"trunk\" class=\"robot_collision\" type=\"box\" size=\"" << mjcf_vec(0.5 * r.trunk_size_m)
    << "\" rgba=\"0.3 0.3 0.35 1\"/>\n"
    << "<site name=\"imu\" pos=\"0 0 0\" size=\"0.01\"/>\n"
    << "<camera name=\"track\" mode=\"trackcom\" pos=\"0 -2.5 0.6\" xyaxes=\"1 0 0 0 0.25 1\"/>\n";
  for (int leg = 0; leg < kNumLegs; ++leg) s << leg_xml(r, leg, foot_friction);
  s << payload_xml(o) << "</body>\n";
  return s.str();
}

std::string actuators_and_sensors(const MjcfOptions& o) {
  std::ostringstream s;
  s << "<actuator>\n";
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const std::string name = std::string(kLegPrefix[leg]) + "_" + kJointSuffix[j];
      s << "<motor name=\"" << name << "\" joint=\"" << name << "\" gear=\"1\" ctrlrange=\""
        << mjcf_number(-o.torque_limit_Nm[j]) << " " << mjcf_number(o.torque_limit_Nm[j]) << "\"/>\n";
    }
  s << "</actuator>\n<sensor>\n"
    << "<framequat name=\"imu_quat\" objtype=\"site\" objname=\"imu\"/>\n"
    << "<gyro name=\"imu_gyro\" site=\"imu\"/>\n"
    << "<accelerometer name=\"imu_accel\" site=\"imu\"/>\n"
    << "</sensor>\n";
  return s.str();
}

}  // namespace

std::string build_mjcf(const RobotModel& r, const MjcfOptions& o) {
  const SimulationParams& sp = r.simulation;
  const double foot_friction = std::min(r.foot_friction, o.ground_friction);
  std::ostringstream s;
  s << "<mujoco model=\"" << r.name << "\">\n"
    << "<!-- generated from " << r.name << ".yaml by cmpc::sim::build_mjcf; do not edit -->\n"
    << "<compiler autolimits=\"true\" angle=\"radian\"/>\n"
    << "<option timestep=\"" << mjcf_number(sp.timestep_s) << "\" gravity=\"0 0 " << mjcf_number(-r.gravity_mps2)
    << "\" cone=\"" << sp.cone << "\" solver=\"" << sp.solver << "\" iterations=\"" << sp.iterations
    << "\" integrator=\"Euler\"/>\n"
    << "<size nconmax=\"" << sp.nconmax << "\" njmax=\"" << sp.njmax << "\"/>\n"
    << "<visual><global offwidth=\"1280\" offheight=\"720\"/><quality offsamples=\"0\"/></visual>\n"
    << "<default>\n"
    << "<geom contype=\"0\" conaffinity=\"0\" condim=\"3\"/>\n"
    << "<default class=\"visual\"><geom group=\"1\" rgba=\"0.7 0.2 0.2 1\"/></default>\n"
    << "<default class=\"robot_collision\"><geom contype=\"1\" conaffinity=\"0\" group=\"2\" rgba=\"0.1 0.1 0.1 1\"/></default>\n"
    << "<default class=\"terrain\"><geom contype=\"1\" conaffinity=\"1\" group=\"0\" friction=\""
    << mjcf_number(o.ground_friction) << " 0.005 0.0001\" rgba=\"0.36 0.38 0.41 1\" material=\"terrain\"/></default>\n"
    << "</default>\n"
    << "<asset>\n<texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.35 0.4 0.45\" rgb2=\"0.45 0.5 0.55\" "
       "width=\"512\" height=\"512\"/>\n"
    << "<material name=\"grid\" texture=\"grid\" texrepeat=\"1 1\" texuniform=\"true\"/>\n"
    // steps, ramps and debris: matte, so that treads lit from above are not drawn saturated white
    << "<material name=\"terrain\" specular=\"0.05\" shininess=\"0.1\"/>\n"
    << o.asset_xml << "</asset>\n"
    << "<worldbody>\n<light name=\"sun\" pos=\"0 0 5\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  // the robot first, so that its joints take qpos[0..19) and qvel[0..18) whatever the terrain holds
  s << trunk_xml(r, o, foot_friction);
  if (o.world_xml.empty())
    s << "<geom name=\"floor\" class=\"terrain\" type=\"plane\" size=\"0 0 1\" material=\"grid\"/>\n";
  else
    s << o.world_xml;
  s << "</worldbody>\n" << actuators_and_sensors(o) << "</mujoco>\n";
  return s.str();
}

}  // namespace cmpc::sim
