#pragma once
// The operating envelope (issue 19): per gait, the commands this robot with this controller is
// measured to hold. It is data, one file per robot (robots/envelopes/<robot>.yaml, named by the
// robot file's `envelope:` key, read by src/cmpc/config/envelope_file.hpp), written by
// tools/envelope.py: a limit is published only if it holds on at least `min_held` of `seeds`
// sensor-noise seeds (Kalman estimator, lying start, docs/results.md "Envelope").
//
// The transition guard (transition_guard.hpp) clamps every operator command to the envelope of the
// gait it asks for, so `cmpc run`, `cmpc view`, the gamepad, Python and DDS all stay inside it:
//   - the body height to [body_height_min_m, body_height_max_m];
//   - the velocities (v_x, v_y, yaw rate) onto the ellipsoid through the axis limits, scaled by
//     s in (0, 1] (the felt friction's share of the nominal, transitions.envelope_follows_friction):
//       n = sqrt((v_x / (s a_x))^2 + (v_y / (s a_y))^2 + (w / (s a_w))^2),   a_x = vx_max_mps for
//       v_x >= 0, -vx_min_mps otherwise;  if n > 1 every velocity is divided by n.
//     An axis limit of 0 forces that velocity to 0. The axis limits are what was measured (one axis
//     at a time); the ellipsoid is the documented rule for combined commands.
// A gait the file does not list holds nothing that was measured: the guard refuses it (keeps the
// running gait, flag kGuardRefused). Without an envelope file nothing is clamped.
// Pure functions: allocation free, no exceptions.
#include <array>
#include <string>

#include "cmpc/common/gait_id.hpp"
#include "cmpc/common/operator_command.hpp"

namespace cmpc {

/// One gait's limits. Velocities in the heading frame; yaw rate about world z.
struct GaitEnvelope {
  bool listed = false;            ///< the file lists the gait (else it is refused)
  double vx_min_mps = 0.0;        ///< fastest backward command held (<= 0)
  double vx_max_mps = 0.0;        ///< fastest forward command held (>= 0)
  double vy_max_mps = 0.0;        ///< fastest sideways command held, either side (>= 0)
  double yaw_rate_max_dps = 0.0;  ///< fastest turn held, either way (>= 0)
  double body_height_min_m = 0.0; ///< body height range held at the forward limit
  double body_height_max_m = 0.0;
  /// The entry speeds the guard used when the envelope was measured (config/gaits.yaml, scaled to
  /// the robot): recorded so the file states every limit; the guard reads them from the gait table
  /// (a test checks the two agree).
  double entry_max_vx_mps = 0.0, entry_max_vy_mps = 0.0, entry_max_yaw_rate_dps = 0.0;
};

struct Envelope {
  std::string file;       ///< the file read; empty: no envelope (nothing is clamped)
  std::string robot;      ///< the robot it was measured on
  int seeds = 0;          ///< noise seeds each limit was tried on
  int min_held = 0;       ///< ... and held on at least this many
  std::array<GaitEnvelope, kNumGaits> gaits{};

  bool present() const { return !file.empty(); }
  const GaitEnvelope& of(GaitId g) const { return gaits[static_cast<int>(g)]; }
};

/// The command with its body height clamped to e's range and its velocities scaled onto e's
/// ellipsoid shrunk by speed_scale (header comment). The gait and the swing settings are kept.
/// speed_scale is clamped to [0, 1].
OperatorCommand clamp_to_envelope(const GaitEnvelope& e, double speed_scale, const OperatorCommand& command);

}  // namespace cmpc
