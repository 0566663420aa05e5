#pragma once
// The random operator (issue 19, `cmpc sweep --vary operator`): a pure, deterministic function
// (envelope, spec, robot, seed) -> a scenario's commands, duration, terrain and pushes, drawn the
// way an operator with a gamepad drives, always inside the robot's envelope file
// (control/envelope.hpp), with tags saying what the run holds (gaits, terrain class, a timeline of
// typed events) so a sweep can report survival per gait, per terrain and per event type.
//
// What a program draws (every figure a field of OperatorSpec):
//   - the duration, uniform in duration_s (20-40 s). The robot starts as the base scenario says
//     (lying: the stand-up takes standup_s); the operator acts from start_s on, one action every
//     action_gap_s (uniform), none in the last quiet_end_s.
//   - actions, each a short list of `commands` entries (heading-frame velocities, yaw rate, body
//     height, gait, ramp_s) and one or two events:
//       speed_change       a new stick position on the gait's envelope ellipsoid;
//       turn               the same with the yaw rate dominant (|u_w| >= turn_min_share);
//       reversal           the stick thrown to the other side at once (ramp 0); from a slow
//                          command a speed_change to at least reversal_min_fraction first;
//       stop_at_speed      `stand` commanded while the command moves (the stop-from-top-speed
//                          action first holds full stick forward for top_hold_s);
//       switch_at_rest     a gait switch while the command is within the dead band (standing);
//       switch_at_speed    a switch into a walking gait while the command moves;
//       stand_velocity     a velocity commanded in `stand` (or `stand` pressed with the stick
//                          held), drawn on the stepping gait's envelope (transitions.stepping_gait,
//                          trot: a standing robot steps in it);
//       height_change      a body height uniform in the gait's body_height_m range;
//     and pushes (push events), independent of the actions: a count uniform in push_count, one
//     per equal slot of [start_s + 1, duration - 1] at a uniform time in its slot, each a 0.1 s
//     force in a uniform horizontal direction of the body frame whose impulse gives the whole robot
//     a speed change uniform in push_speed_mps (0.4-1.25 m/s: 19-59 N s on the 47 kg Cheetah 3).
//   - velocities: a stick direction u (unit, in units of the axis limits: u_x = v_x / a_x, ...) with
//     one to three axes, times a fraction f in [0, 1], f = 1 with probability full_stick (operators
//     push sticks to the end): v = f u a. So every velocity lies on or inside the ellipsoid the
//     guard clamps to; at a gait switch the command is clamped onto the new gait's ellipsoid
//     (clamp_to_envelope with scale 1: the stick stays, the value is held to what the gait holds).
//     Only gaits the envelope lists are drawn. Ramps: 0 (abrupt) with probability abrupt, else
//     uniform in ramp_s.
//   - one terrain class per run (weights terrain_weights): flat (friction flat_friction), low
//     friction (flat, low_friction), slope (a saw-tooth along x of ramps up and down at a uniform
//     angle in slope_deg, lengths slope_length_m, level parts slope_level_m between them, infinite
//     in y; the start is level), rough (a heightfield of amplitude uniform in rough_amplitude_m)
//     or debris (static boxes of edges in debris_size_m, debris_per_m2 of them); slope, rough and
//     debris with a friction uniform in friction. The terrain covers where the robot can go:
//     `reach_m` bounds its travel (1.2 times the commanded path length, plus 1 m per push and
//     2 m); the slopes span +-reach_m in x and y; rough ground covers the square
//     +-min(reach_m, patch_half_max_m) (its cells grow past rough_max_cells); debris covers
//     the square +-min(reach_m, patch_half_max_m, half the side that holds debris_max_count boxes:
//     14 m), since every static box costs simulation time at every step (2000 boxes: 3x real time).
//     Beyond the square the ground is flat (patch_half_m says how far it reaches). In the 400-run
//     measurement of docs/reliability.md (2026-12-22) the largest of |x|, |y| a run reached was
//     8 m for the median run, 23 m at the 95th percentile, 43 m at most; 16 of the 69 debris runs
//     and 1 of the 73 rough runs left their square for a while.
// Lengths of the terrain scale with length_scale (the robot's nominal body height over Cheetah 3's
// 0.45 m); angles, frictions and push speeds do not.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cmpc/control/envelope.hpp"
#include "cmpc/scenario/scenario.hpp"

namespace cmpc::scenario {

enum class TerrainClass : int { kFlat = 0, kLowFriction, kSlope, kRough, kDebris };
inline constexpr int kNumTerrainClasses = 5;
const char* terrain_class_name(TerrainClass c);

enum class OperatorEventType : int {
  kSpeedChange = 0,
  kTurn,
  kReversal,
  kStopAtSpeed,
  kSwitchAtRest,
  kSwitchAtSpeed,
  kStandVelocity,
  kHeightChange,
  kPush,
};
inline constexpr int kNumOperatorEventTypes = 9;
const char* operator_event_name(OperatorEventType t);

struct OperatorEvent {
  double t_s = 0.0;
  OperatorEventType type = OperatorEventType::kSpeedChange;
  GaitId gait = GaitId::kStand;       ///< the gait commanded after the event (a push: the gait commanded then)
  GaitId from_gait = GaitId::kStand;  ///< the gait commanded before it
  /// The event's size: velocity events and switches, the command's share of its gait's ellipsoid
  /// after (stop_at_speed, switch_at_speed: before) the event, 0..1; height_change, the new height
  /// (m); push, the speed change it gives the robot (m/s).
  double size = 0.0;
  double direction_deg = 0.0;  ///< push: its direction in the body frame (0 forward, 90 left)
};

/// Relative weights of the operator's actions.
struct ActionWeights {
  double speed_change = 0.30, turn = 0.12, reversal = 0.10, gait_switch = 0.22, stop_from_top = 0.08,
         stand_velocity = 0.06, height_change = 0.12;
};

/// OperatorSpec::length_scale is the robot's nominal body height over this (Cheetah 3's).
inline constexpr double kOperatorReferenceHeight_m = 0.45;

struct OperatorSpec {
  Range duration_s{20.0, 40.0};
  double start_s = 2.0;                 ///< the first action (after the stand-up from lying)
  double quiet_end_s = 1.0;             ///< no action in the last second
  Range action_gap_s{1.0, 4.0};         ///< time between actions
  ActionWeights walking;                ///< a walking gait is commanded
  /// In stand: a switch, a velocity in stand or a height change (the other actions need a gait).
  double stand_switch = 0.6, stand_velocity = 0.25, stand_height = 0.15;
  double full_stick = 0.4;              ///< probability of a full stick (f = 1)
  double abrupt = 0.5;                  ///< probability of a ramp of 0
  Range ramp_s{0.2, 1.5};
  double turn_min_share = 0.7;          ///< a turn's |u_w| at least this
  double reversal_min_fraction = 0.5;   ///< a reversal throws a stick of at least this share
  Range top_fraction{0.9, 1.0};         ///< the stop-from-top-speed action's forward stick ...
  Range top_hold_s{2.0, 4.0};           ///< ... held this long before stand
  Range height_ramp_s{0.0, 1.0};
  GaitId stepping_gait = GaitId::kTrot; ///< whose envelope a velocity in stand is drawn on
  double rest_mps = 0.05, rest_dps = 3.0;  ///< a command within these is at rest (the guard's dead band)
  // pushes
  std::array<int, 2> push_count{0, 3};  ///< uniform integer, both ends included
  Range push_speed_mps{0.4, 1.25};
  double push_duration_s = 0.1;
  // terrain
  std::array<double, kNumTerrainClasses> terrain_weights{2.0, 1.0, 1.0, 1.0, 1.0};  ///< flat counts double
  Range flat_friction{0.6, 0.8};
  Range low_friction{0.4, 0.5};
  Range friction{0.4, 0.8};             ///< slope, rough, debris
  Range slope_deg{5.0, 15.0};
  Range slope_length_m{2.0, 5.0};
  Range slope_level_m{1.5, 3.0};
  Range rough_amplitude_m{0.015, 0.03};
  double rough_cell_m = 0.05;
  double rough_max_cells = 2.0e6;
  Range debris_size_m{0.02, 0.05};
  double debris_per_m2 = 0.5;
  int debris_max_count = 400;
  double patch_half_max_m = 35.0;
  double length_scale = 1.0;
};

struct OperatorProgram {
  double duration_s = 0.0;
  std::vector<CommandEntry> commands;
  sim::TerrainSpec terrain;
  std::vector<Disturbance> pushes;
  TerrainClass terrain_class = TerrainClass::kFlat;
  std::uint32_t gaits = 0;   ///< bit 1 << GaitId of every gait commanded (stand always)
  std::uint32_t events = 0;  ///< bit 1 << OperatorEventType of every event type present
  std::vector<OperatorEvent> timeline;  ///< in time order
  double reach_m = 0.0;      ///< the travel bound the terrain was sized for
  double patch_half_m = 0.0; ///< rough, debris: the half side of their square (< reach_m: capped; header comment)
};

/// The program of `seed` (header comment). `env` must list `stand` (load_envelope checks it) and
/// at least one other gait; robot_mass_kg sizes the pushes, nominal_height_m is the height held
/// before the first height command. Throws std::invalid_argument for an envelope with no walking
/// gait.
OperatorProgram make_operator_program(const Envelope& env, const OperatorSpec& spec, double robot_mass_kg,
                                      double nominal_height_m, std::uint64_t seed);

/// The base scenario with the program's commands, duration, terrain and pushes (its robot,
/// estimator, initial state, overrides and seed kept; its expectations reduced to no fall).
Scenario apply_operator_program(const Scenario& base, const OperatorProgram& p);

/// "slope: ramps at 12.3 deg, 3.4 m long, 2.1 m level between, over +-37.6 m; friction 0.553".
std::string describe_terrain(const OperatorProgram& p);

/// "12.30 s switch_at_speed trot -> bound (0.85)", one line per event.
std::string describe_event(const OperatorEvent& e);

/// "stand+trot+bound" (bits of OperatorProgram::gaits) and back; parse returns false on an unknown name.
std::string gait_set_text(std::uint32_t gaits);
bool parse_gait_set(const std::string& text, std::uint32_t& gaits);
/// "push+reversal" (bits of OperatorProgram::events) and back.
std::string event_set_text(std::uint32_t events);
bool parse_event_set(const std::string& text, std::uint32_t& events);
bool parse_terrain_class(const std::string& text, TerrainClass& c);
bool parse_operator_event(const std::string& text, OperatorEventType& t);

}  // namespace cmpc::scenario
