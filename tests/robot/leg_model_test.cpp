// The leg model (src/cmpc/robot/leg_model.hpp) against MuJoCo's own numbers on the generated MJCF
// with the trunk welded to the world: foot position, Jacobian, mass matrix (armature included),
// bias forces, Jdot qdot (the foot's acceleration at qacc = 0), Lambda and IK; IK round trips;
// Jdot qdot against finite differences.
#include "cmpc/robot/leg_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <array>
#include <random>

#include "cmpc/config/robot_file.hpp"
#include "cmpc/sim/mjcf_builder.hpp"
#include "cmpc/sim/mujoco_model.hpp"

namespace cmpc {
namespace {

const std::string kRobotYaml = std::string(CMPC_SOURCE_DIR) + "/robots/cheetah3.yaml";

class LegModelVsMujoco : public ::testing::Test {
 protected:
  void SetUp() override {
    robot = load_robot_model(kRobotYaml);
    sim::MjcfOptions o;
    o.fixed_base = true;
    o.trunk_pos_m = Vec3(0.1, -0.2, 1.5);
    o.trunk_quat = Quat(Eigen::AngleAxisd(0.3, Vec3(0.2, 1.0, -0.4).normalized()));
    o.world_xml = " ";  // no floor: nothing touches
    R = o.trunk_quat.toRotationMatrix();
    p_trunk = o.trunk_pos_m;
    model = sim::load_model_from_xml(sim::build_mjcf(robot, o));
    data.reset(mj_makeData(model.get()));
  }

  /// Sets random q and dq of all legs, runs the forward pipeline.
  void randomize(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 12; ++i) {
      q[i] = (i % 3 == 2 ? 1.2 + 1.0 * u(rng) : 1.0 * u(rng));
      dq[i] = 8.0 * u(rng);
      data->qpos[i] = q[i];
      data->qvel[i] = dq[i];
    }
    mj_forward(model.get(), data.get());
  }

  RobotModel robot;
  Mat3 R;
  Vec3 p_trunk;
  sim::ModelPtr model;
  sim::DataPtr data;
  Vec12 q, dq;
};

TEST_F(LegModelVsMujoco, KinematicsAndDynamicsMatch) {
  ASSERT_EQ(model->nv, 12);
  std::mt19937 rng(7);
  std::vector<mjtNum> jac(3 * model->nv), M(model->nv * model->nv);
  const Vec3 gravity_body = R.transpose() * Vec3(0, 0, -robot.gravity_mps2);
  for (int trial = 0; trial < 20; ++trial) {
    randomize(rng);
    mj_fullM(model.get(), M.data(), data->qM);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 ql = q.segment<3>(3 * leg), dql = dq.segment<3>(3 * leg);
      LegDynamics dyn;
      compute_leg_dynamics(robot, leg, ql, dql, gravity_body, dyn);
      const int site = sim::require_id(model.get(), mjOBJ_SITE, std::string(sim::kLegPrefix[leg]) + "_foot");
      const Vec3 p_world(data->site_xpos[3 * site], data->site_xpos[3 * site + 1], data->site_xpos[3 * site + 2]);
      EXPECT_LT((dyn.p_foot_body_m - R.transpose() * (p_world - p_trunk)).norm(), 1e-9);
      EXPECT_LT((foot_position_body(robot, leg, ql) - dyn.p_foot_body_m).norm(), 1e-12);
      mj_jacSite(model.get(), data.get(), jac.data(), nullptr, site);
      Mat3 J_mj;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) J_mj(r, c) = jac[r * model->nv + 3 * leg + c];
      EXPECT_LT((dyn.J - R.transpose() * J_mj).norm(), 1e-9);
      EXPECT_LT((foot_jacobian_body(robot, leg, ql) - dyn.J).norm(), 1e-12);
      Mat3 M_mj;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) M_mj(r, c) = M[(3 * leg + r) * model->nv + 3 * leg + c];
      EXPECT_LT((dyn.M - M_mj).norm(), 1e-6) << "leg " << leg << "\n" << dyn.M << "\n" << M_mj;
      const Vec3 bias_mj(data->qfrc_bias[3 * leg], data->qfrc_bias[3 * leg + 1], data->qfrc_bias[3 * leg + 2]);
      EXPECT_LT((dyn.c_Nm + dyn.g_Nm - bias_mj).norm(), 1e-6) << "leg " << leg;
      EXPECT_LT((dyn.v_foot_body_mps - dyn.J * dql).norm(), 1e-12);
    }
  }
}

TEST_F(LegModelVsMujoco, GravityAndCoriolisSplit) {
  // g alone: MuJoCo's bias at zero velocity
  std::mt19937 rng(11);
  randomize(rng);
  for (int i = 0; i < 12; ++i) data->qvel[i] = 0.0;
  mj_forward(model.get(), data.get());
  const Vec3 gravity_body = R.transpose() * Vec3(0, 0, -robot.gravity_mps2);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegDynamics dyn;
    compute_leg_dynamics(robot, leg, q.segment<3>(3 * leg), dq.segment<3>(3 * leg), gravity_body, dyn);
    const Vec3 g_mj(data->qfrc_bias[3 * leg], data->qfrc_bias[3 * leg + 1], data->qfrc_bias[3 * leg + 2]);
    EXPECT_LT((dyn.g_Nm - g_mj).norm(), 1e-6);
    EXPECT_GT(dyn.c_Nm.norm(), 1e-3);  // nonzero velocity gives Coriolis torques
    // G(q) alone: the same for the same gravity, linear in it, and 0 without gravity (free fall)
    const Vec3 q_leg = q.segment<3>(3 * leg);
    EXPECT_LT((gravity_torques_Nm(robot, leg, q_leg, gravity_body) - g_mj).norm(), 1e-9);
    EXPECT_LT((gravity_torques_Nm(robot, leg, q_leg, 2.5 * gravity_body) - 2.5 * g_mj).norm(), 1e-9);
    EXPECT_LT(gravity_torques_Nm(robot, leg, q_leg, Vec3::Zero()).norm(), 1e-12);
  }
}

// Jdot qdot, Lambda and IK against MuJoCo: the foot site's acceleration with qacc = 0 and no
// gravity is Jdot qdot; Lambda^-1 = J M^-1 J^T with MuJoCo's J and its M solve; an IK solution
// put into MuJoCo's qpos puts MuJoCo's foot site on the target.
TEST_F(LegModelVsMujoco, JdotQdotLambdaAndIkMatch) {
  model->opt.disableflags |= mjDSBL_GRAVITY;
  std::mt19937 rng(13);
  std::vector<mjtNum> jac(3 * model->nv), minv_jt(3 * model->nv), jt(3 * model->nv);
  int ik_checked = 0, lambda_checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    randomize(rng);
    for (int i = 0; i < model->nv; ++i) data->qacc[i] = 0.0;
    mj_rnePostConstraint(model.get(), data.get());
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 ql = q.segment<3>(3 * leg), dql = dq.segment<3>(3 * leg);
      LegDynamics dyn;
      compute_leg_dynamics(robot, leg, ql, dql, Vec3::Zero(), dyn);
      const int site = sim::require_id(model.get(), mjOBJ_SITE, std::string(sim::kLegPrefix[leg]) + "_foot");
      mjtNum acc[6];
      mj_objectAcceleration(model.get(), data.get(), mjOBJ_SITE, site, acc, 0);  // world frame
      const Vec3 a_world(acc[3], acc[4], acc[5]);
      EXPECT_LT((dyn.Jdot_qdot - R.transpose() * a_world).norm(), 1e-6 * (1.0 + a_world.norm()))
          << "leg " << leg << ": " << dyn.Jdot_qdot.transpose() << " vs " << (R.transpose() * a_world).transpose();
      // Lambda: A = J M^-1 J^T from MuJoCo (world), ours in the body frame: A_body = R^T A R
      mj_jacSite(model.get(), data.get(), jac.data(), nullptr, site);
      Mat3 A_world;
      for (int r = 0; r < 3; ++r) {
        for (int i = 0; i < model->nv; ++i) jt[i] = jac[r * model->nv + i];
        mj_solveM(model.get(), data.get(), minv_jt.data(), jt.data(), 1);
        for (int c = 0; c < 3; ++c) {
          double sum = 0.0;
          for (int i = 0; i < model->nv; ++i) sum += jac[c * model->nv + i] * minv_jt[i];
          A_world(c, r) = sum;
        }
      }
      const Mat3 A_body = R.transpose() * A_world * R;
      // near a straight leg A's small eigenvalues are clamped at 1e-3 (leg_model.cpp): skip those
      Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (A_body + A_body.transpose()));
      if (eig.eigenvalues().minCoeff() > 1.1e-3) {
        EXPECT_LT((dyn.Lambda * A_body - Mat3::Identity()).norm(), 1e-6) << "leg " << leg;
        ++lambda_checked;
      }
    }
    // IK of MuJoCo's foot positions, then MuJoCo's kinematics at the IK solution
    std::array<Vec3, kNumLegs> target_world;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const int site = sim::require_id(model.get(), mjOBJ_SITE, std::string(sim::kLegPrefix[leg]) + "_foot");
      target_world[leg] = Vec3(data->site_xpos[3 * site], data->site_xpos[3 * site + 1], data->site_xpos[3 * site + 2]);
    }
    std::array<bool, kNumLegs> solved{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 p_body = R.transpose() * (target_world[leg] - p_trunk);
      if (p_body.z() > robot.p_abad_body_m[leg].z() - 0.05 || q[3 * leg + 2] <= 0.05) continue;  // IK's branch
      Vec3 q_ik;
      solved[leg] = inverse_kinematics(robot, leg, p_body, q_ik);
      if (solved[leg])
        for (int j = 0; j < 3; ++j) data->qpos[3 * leg + j] = q_ik[j];
    }
    mj_kinematics(model.get(), data.get());
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!solved[leg]) continue;
      const int site = sim::require_id(model.get(), mjOBJ_SITE, std::string(sim::kLegPrefix[leg]) + "_foot");
      const Vec3 p(data->site_xpos[3 * site], data->site_xpos[3 * site + 1], data->site_xpos[3 * site + 2]);
      EXPECT_LT((p - target_world[leg]).norm(), 1e-9) << "leg " << leg;
      ++ik_checked;
    }
  }
  EXPECT_GT(ik_checked, 20);
  EXPECT_GT(lambda_checked, 40);
}

TEST(LegModel, JdotQdotMatchesFiniteDifferences) {
  const RobotModel robot = load_robot_model(kRobotYaml);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int leg = trial % 4;
    const Vec3 q(0.5 * u(rng), u(rng), 1.3 + u(rng)), dq(5 * u(rng), 5 * u(rng), 5 * u(rng));
    LegDynamics dyn;
    compute_leg_dynamics(robot, leg, q, dq, Vec3(0, 0, -9.81), dyn);
    const double h = 1e-6;
    const Mat3 Jdot = (foot_jacobian_body(robot, leg, q + h * dq) - foot_jacobian_body(robot, leg, q - h * dq)) / (2 * h);
    EXPECT_LT((dyn.Jdot_qdot - Jdot * dq).norm(), 1e-6 * (1.0 + dyn.Jdot_qdot.norm()));
  }
}

TEST(LegModel, OperationalSpaceInertiaInvertsJMinvJt) {
  const RobotModel robot = load_robot_model(kRobotYaml);
  LegDynamics dyn;
  compute_leg_dynamics(robot, 1, Vec3(0.1, -0.8, 1.6), Vec3::Zero(), Vec3(0, 0, -9.81), dyn);
  const Mat3 A = dyn.J * dyn.M.inverse() * dyn.J.transpose();
  EXPECT_LT((dyn.Lambda * A - Mat3::Identity()).norm(), 1e-9);
  // a straight leg is singular: the regularised Lambda stays finite
  compute_leg_dynamics(robot, 1, Vec3(0.0, 0.0, 0.0), Vec3::Zero(), Vec3(0, 0, -9.81), dyn);
  EXPECT_TRUE(dyn.Lambda.allFinite());
  EXPECT_LT(dyn.Lambda.norm(), 2000.0);
}

TEST(LegModel, InverseKinematicsRoundTrip) {
  const RobotModel robot = load_robot_model(kRobotYaml);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int leg = trial % 4;
    const Vec3 q(0.6 * u(rng), 1.2 * u(rng), 1.5 + 1.2 * u(rng));  // knee > 0: the IK branch
    const Vec3 p = foot_position_body(robot, leg, q);
    if (p.z() > robot.p_abad_body_m[leg].z() - 0.05) continue;  // IK assumes the foot below the hip
    Vec3 q_ik;
    ASSERT_TRUE(inverse_kinematics(robot, leg, p, q_ik));
    EXPECT_LT((foot_position_body(robot, leg, q_ik) - p).norm(), 1e-9);
    EXPECT_LT((q_ik - q).norm(), 1e-7) << q.transpose() << " vs " << q_ik.transpose();
  }
}

TEST(LegModel, InverseKinematicsClampsUnreachablePoints) {
  const RobotModel robot = load_robot_model(kRobotYaml);
  const Vec3 hip = robot.p_abad_body_m[0] + Vec3(0, -robot.abad_link_m, 0);
  Vec3 q;
  EXPECT_FALSE(inverse_kinematics(robot, 0, hip + Vec3(0, 0, -1.0), q));
  const Vec3 p = foot_position_body(robot, 0, q);
  EXPECT_NEAR((p - hip).norm(), robot.thigh_m + robot.shank_m, 1e-6);  // stretched towards it
  EXPECT_LT(p.x() - hip.x(), 1e-6);
  EXPECT_TRUE(q.allFinite());
}

}  // namespace
}  // namespace cmpc
