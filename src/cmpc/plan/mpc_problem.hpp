#pragma once
// Assembles one MPC update's input from the plan (Sec. IV-B, IV-C, V): reference trajectory,
// contact table and the foot positions r_i over the horizon. Shared by the controller, the
// benchmark and `cmpc qp dump`, so that all three pose the very same problem.
#include <array>
#include <limits>

#include "cmpc/gait/gait_schedule.hpp"
#include "cmpc/mpc/convex_mpc.hpp"
#include "cmpc/plan/footholds.hpp"
#include "cmpc/plan/reference.hpp"

namespace cmpc {

/// What the plan knows at one instant.
struct PlanState {
  BodyState body;                                   ///< current state; p_world_m starts the reference
  Vec3 measured_p_world_m = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  ///< x0's position (NaN: body.p_world_m)
  BodyMotionCommand command;                        ///< filtered operator command
  std::array<bool, kNumLegs> contact_now{};         ///< feet the controller treats as down
  std::array<Vec3, kNumLegs> p_foot_world_m{};      ///< current foot positions
  std::array<Vec3, kNumLegs> foothold_world_m{};    ///< next footholds
  /// The MPC body's COM from the trunk's body origin (whose position the state holds), world frame
  /// (R_body_to_world mpc.com_body_m): the lever arms r_i start at the COM, not the origin.
  Vec3 com_offset_world_m = Vec3::Zero();
};

/// What plan_footholds plans from, besides the gait and the foothold gains.
struct FootholdRequest {
  double phase = 0.0;                                 ///< gait phase now, [0, 1)
  std::array<Vec3, kNumLegs> nominal_feet_body_m{};   ///< each hip's nominal foot point, body frame (z ignored)
  BodyState body;                                     ///< the trunk now
  BodyMotionCommand command;                          ///< filtered command (velocity, yaw rate)
  double body_height_m = 0.45;                        ///< h of the centripetal term (footholds.hpp)
  double ground_z_m = 0.0;                            ///< foothold z under the COM, world frame
  double ground_slope = 0.0;                          ///< dz/dx of the footholds' plane along the heading
  double ground_slope_cross = 0.0;                    ///< dz/dy of that plane across the heading (left)
  double gravity_mps2 = 9.8;                          ///< g of the centripetal term
};

/// Footholds of all legs by eq. (33) and the terms of footholds.hpp: for each leg, the hip's
/// nominal foot point carried along the reference (commanded velocity and yaw rate) to the leg's
/// next touch-down. The footholds' z lies on the plane z = ground_z_m + ground_slope * dx +
/// ground_slope_cross * dy, (dx, dy) the foothold's forward and left distance from the COM
/// (heading frame).
void plan_footholds(const GaitParams& gait, const FootholdParams& params, const FootholdRequest& request,
                    std::array<Vec3, kNumLegs>& footholds_world_m);

/// Fills `in` (x0, x_ref, contacts, r_world_m) for a horizon of `horizon` steps of dt_s. Step 0's
/// contacts are the feet down now (early and late touch-downs included), later steps follow the
/// schedule. A foot down now keeps its spot until it next lifts off; later stances use its
/// foothold.
void build_mpc_input(const GaitParams& gait, double phase, int horizon, double dt_s, double gravity_mps2,
                     const PlanState& plan, MpcInput& in);

}  // namespace cmpc

namespace cmpc {

/// Makes the height reference dynamically feasible where the gait has every foot in the air:
/// over a flight of duration T (from the gait's schedule, even where it extends past the
/// horizon or began before now) the reference follows the symmetric ballistic arc
///   z = z_nom + (g/2) tau (T - tau),   vz = g (T/2 - tau)      (tau: time since take-off),
/// and the state at take-off asks for the take-off speed g T / 2. The paper keeps z constant;
/// with a constant z a long flight (the pronk's 350 ms) is unreachable and the optimum is a
/// short hop that lands too low. With the arc, the MPC plans the jump of about g T^2 / 8
/// (15 cm for the pronk) that the paper reports. Gaits without flight are untouched.
void ballistic_flight_reference(const GaitParams& gait, double phase, int horizon, double dt_s, double gravity_mps2,
                                std::array<StateVec, kMaxHorizon>& x_ref);

}  // namespace cmpc
