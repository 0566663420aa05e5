#include "cmpc/math/rotation.hpp"
#include "cmpc/math/units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cmpc {

Mat3 skew(const Vec3& x) {
  Mat3 s;
  s << 0.0, -x.z(), x.y(),  //
      x.z(), 0.0, -x.x(),   //
      -x.y(), x.x(), 0.0;
  return s;
}

Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Mat3 rotation_from_rpy(const Vec3& rpy) { return rot_z(rpy.z()) * rot_y(rpy.y()) * rot_x(rpy.x()); }

Vec3 rpy_from_rotation(const Mat3& R) {
  // R = Rz Ry Rx: R(2,0) = -sin(pitch), R(2,1) = cos(pitch) sin(roll), R(2,2) = cos(pitch) cos(roll),
  // R(1,0) = sin(yaw) cos(pitch), R(0,0) = cos(yaw) cos(pitch).
  const double s_pitch = std::clamp(-R(2, 0), -1.0, 1.0);
  const double pitch = std::asin(s_pitch);
  const double c_pitch = std::sqrt(R(2, 1) * R(2, 1) + R(2, 2) * R(2, 2));
  if (c_pitch < 1e-9) {
    // Gimbal lock: only yaw - sign(pitch) * roll is observable; choose roll = 0.
    return Vec3(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  }
  return Vec3(std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), c_pitch), std::atan2(R(1, 0), R(0, 0)));
}

Mat3 euler_rate_to_omega_world(const Vec3& rpy) {
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Mat3 e;
  e << cp * cy, -sy, 0,  //
      cp * sy, cy, 0,    //
      -sp, 0, 1;
  return e;
}

Mat3 omega_world_to_euler_rate(const Vec3& rpy) {
  const double cp = std::cos(rpy.y()), tp = std::tan(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Mat3 e;
  e << cy / cp, sy / cp, 0,  //
      -sy, cy, 0,            //
      cy * tp, sy * tp, 1;
  return e;
}

Mat3 omega_world_to_euler_rate_approx(double yaw) { return rot_z(yaw).transpose(); }

Mat3 inertia_world(const Mat3& R, const Mat3& I_body) { return R * I_body * R.transpose(); }

Mat3 inertia_world_approx(double yaw, const Mat3& I_body) {
  const Mat3 rz = rot_z(yaw);
  return rz * I_body * rz.transpose();
}

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

Mat3 ground_frame(const Vec3& n) {
  const Vec3 t1 = (Vec3::UnitX() - n.x() * n).normalized();
  Mat3 frame;
  frame.row(0) = t1.transpose();
  frame.row(1) = n.cross(t1).transpose();
  frame.row(2) = n.transpose();
  return frame;
}

}  // namespace cmpc
