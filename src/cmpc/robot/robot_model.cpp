#include "cmpc/robot/robot_model.hpp"

namespace cmpc {

Inertial mirror_y(const Inertial& in) {
  Inertial out = in;
  out.com_m.y() = -in.com_m.y();
  const Mat3 S = Vec3(1.0, -1.0, 1.0).asDiagonal();
  out.inertia_kgm2 = S * in.inertia_kgm2 * S;
  return out;
}

Inertial combine(const Inertial& a, const Inertial& b) {
  Inertial out;
  out.mass_kg = a.mass_kg + b.mass_kg;
  if (out.mass_kg <= 0.0) return out;
  out.com_m = (a.mass_kg * a.com_m + b.mass_kg * b.com_m) / out.mass_kg;
  auto shifted = [&](const Inertial& x) {
    const Vec3 d = x.com_m - out.com_m;
    return Mat3(x.inertia_kgm2 + x.mass_kg * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  out.inertia_kgm2 = shifted(a) + shifted(b);
  return out;
}

double RobotModel::total_mass_kg() const {
  double m = trunk_mass_kg;
  for (const Inertial& l : link_left) m += kNumLegs * l.mass_kg;
  return m + kNumLegs * kJointsPerLeg * rotor_mass_kg;
}

Vec3 foot_from_knee_m(const RobotModel& r, int leg) {
  const Vec3& o = r.foot_offset_m;
  return Vec3(o.x(), o.y() == 0.0 ? 0.0 : leg_side_sign(leg) * o.y(), o.z() - r.shank_m);
}

std::array<Inertial, kJointsPerLeg> leg_link_inertials(const RobotModel& r, int leg) {
  const double side = leg_side_sign(leg);
  std::array<Inertial, kJointsPerLeg> links;
  for (int j = 0; j < kJointsPerLeg; ++j) links[j] = side > 0 ? r.link_left[j] : mirror_y(r.link_left[j]);
  // hip and knee rotors: on the ab/ad link, at the hip axis, spinning about y
  Inertial rotor;
  rotor.mass_kg = r.rotor_mass_kg;
  rotor.com_m = Vec3(0.0, side * r.abad_link_m, 0.0);
  rotor.inertia_kgm2 =
      Vec3(r.rotor_inertia_transverse_kgm2, r.rotor_inertia_spin_kgm2, r.rotor_inertia_transverse_kgm2).asDiagonal();
  links[kAbad] = combine(combine(links[kAbad], rotor), rotor);
  return links;
}

RobotModel with_actuator_limits(const RobotModel& robot, double torque_limit_Nm, double velocity_limit_radps) {
  RobotModel r = robot;
  r.joint_torque_limit_Nm = Vec3::Constant(torque_limit_Nm);
  r.joint_velocity_limit_radps = Vec3::Constant(velocity_limit_radps);
  return r;
}

}  // namespace cmpc
