#pragma once
// Reading an envelope file (robots/envelopes/<robot>.yaml, written by tools/envelope.py) into
// Envelope (src/cmpc/control/envelope.hpp). The form:
//
//   robot: cheetah3        # the robot file's name
//   seeds: 20              # each limit was tried on this many sensor-noise seeds ...
//   min_held: 19           # ... and held on at least this many
//   measured_at: "47e6c80" # informational (the commit measured)
//   gaits:                 # only the gaits that hold something; a gait left out is refused
//     stand: {body_height_m: [0.35, 0.5], entry: {vx_mps: 0.15, vy_mps: 0.15, yaw_rate_dps: 20}}
//     trot:
//       vx_mps: [-1.5, 2.5]      # [backward (<= 0), forward (>= 0)]
//       vy_mps: 1.0              # either side
//       yaw_rate_dps: 240        # either way
//       body_height_m: [0.35, 0.5]
//       entry: {vx_mps: 3.0, vy_mps: 1.5, yaw_rate_dps: 240}
//
// `stand` has only body_height_m and entry (its velocities are 0). Throws YamlError naming the
// file, the line, the field and the expected form.
#include <string>

#include "cmpc/control/envelope.hpp"

namespace cmpc {

/// Loads an envelope file. `robot_name`, when not empty, must equal the file's `robot`.
Envelope load_envelope(const std::string& path, const std::string& robot_name = "");

}  // namespace cmpc
