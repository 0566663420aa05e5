#include "app/mpc_cases.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "cmpc/math/rotation.hpp"
#include "cmpc/plan/mpc_problem.hpp"
#include "cmpc/robot/robot_model.hpp"

namespace cmpc::app {

namespace {

const std::string kSourceDir = CMPC_SOURCE_DIR;

Vec3 vec3(const YAML::Node& map, const std::string& key, const std::string& where) {
  const YAML::Node n = map[key];
  if (!n || !n.IsSequence() || n.size() != 3) throw std::invalid_argument(where + "." + key + ": expected [x, y, z]");
  try {
    return Vec3(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + "." + key + ": expected three numbers");
  }
}

double number(const YAML::Node& map, const std::string& key, const std::string& where) {
  try {
    return map[key].as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + "." + key + ": expected a number");
  }
}

}  // namespace

std::vector<std::string> mpc_case_names() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(kSourceDir + "/bench/cases"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

MpcCase load_mpc_case(const std::string& name_or_path, int horizon_override) {
  const bool is_path = name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml";
  const std::string path = is_path ? name_or_path : kSourceDir + "/bench/cases/" + name_or_path + ".yaml";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::invalid_argument(path + ": no such case file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": malformed YAML: " + e.msg);
  }
  const std::set<std::string> known = {"name", "gait", "horizon", "phase", "state", "command"};
  for (const auto& kv : root)
    if (!known.count(kv.first.as<std::string>()))
      throw std::invalid_argument(path + ": " + kv.first.as<std::string>() + ": unknown key");
  const ControllerConfig config = load_controller_config(kSourceDir + "/config");
  const RobotModel robot = load_robot_model(kSourceDir + "/robots/cheetah3.yaml");
  MpcCase c;
  c.name = root["name"] ? root["name"].as<std::string>() : std::filesystem::path(path).stem().string();
  const std::string gait_name = root["gait"] ? root["gait"].as<std::string>() : "";
  const std::optional<GaitId> gait_id = parse_gait(gait_name);
  if (!gait_id) throw std::invalid_argument(path + ": gait: unknown gait '" + gait_name + "'");
  const GaitParams& gait = config.gaits[static_cast<int>(*gait_id)];
  c.params = config.mpc;
  c.params.horizon = horizon_override > 0 ? horizon_override : root["horizon"] ? root["horizon"].as<int>() : gait.horizon_steps;
  c.params.dt_s = gait.period_s / c.params.horizon;
  validate(c.params);
  const double phase = root["phase"] ? number(root, "phase", path) : 0.0;

  const YAML::Node st = root["state"];
  const YAML::Node cm = root["command"];
  if (!st || !cm) throw std::invalid_argument(path + ": state and command are required");
  PlanState plan;
  plan.body.rpy_rad = vec3(st, "rpy_deg", path + ": state") * (M_PI / 180.0);
  plan.body.R_body_to_world = rotation_from_rpy(plan.body.rpy_rad);
  plan.body.p_world_m = vec3(st, "p_m", path + ": state");
  plan.body.v_world_mps = vec3(st, "v_mps", path + ": state");
  plan.body.omega_world_radps = vec3(st, "omega_dps", path + ": state") * (M_PI / 180.0);
  const double body_height = number(cm, "body_height_m", path + ": command");
  plan.command.v_heading_mps = Vec3(number(cm, "vx_mps", path + ": command"), number(cm, "vy_mps", path + ": command"), 0.0);
  plan.command.yaw_rate_radps = number(cm, "yaw_rate_dps", path + ": command") * M_PI / 180.0;
  plan.command.z_world_m = body_height;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    plan.contact_now[leg] = leg_in_stance(gait, leg, phase);
    Vec3 foot = plan.body.p_world_m + rot_z(plan.body.rpy_rad.z()) * robot.p_foot_nominal_body_m[leg];
    foot.z() = robot.foot_radius_m;
    plan.p_foot_world_m[leg] = foot;
  }
  FootholdRequest request;
  request.phase = phase;
  request.nominal_feet_body_m = robot.p_foot_nominal_body_m;
  request.body = plan.body;
  request.command = plan.command;
  request.body_height_m = body_height;
  request.ground_z_m = robot.foot_radius_m;
  request.gravity_mps2 = robot.gravity_mps2;
  std::array<Vec3, kNumLegs> footholds;
  plan_footholds(gait, config.footholds, request, footholds);
  plan.foothold_world_m = footholds;
  build_mpc_input(gait, phase, c.params.horizon, c.params.dt_s, c.params.gravity_mps2, plan, c.input);
  return c;
}

}  // namespace cmpc::app
