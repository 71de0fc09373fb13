// Slope adaptation (a body positioning mechanism): from the inclinometer, shift the body so the
// vertical projection of the centre of mass moves back over the centre of the configuration
// polygon; in kLevel mode, also turn the body back to horizontal. Through biases only.
//
// Reads:  pitch (and roll, where the robot has it), the commanded feet (for the body height),
//         the previous slope bias.
// Writes: the slope bias (x, y and, in kLevel mode, pitch and roll).
//
// With the body tilted by s about y and its centre of mass h above the feet, the projection of
// the centre of mass lies h tan(s) downhill of where it would be on level ground; a body shift
// of -h tan(s) along x puts it back (likewise +h tan(r) along y for a roll r). The tilt due to
// the ground is the measured one minus the tilt the bias itself asked for.
#pragma once

#include "terrapod/posture/posture.h"
#include "terrapod/posture/rigid_transform.h"
#include "terrapod/robot_interface.h"
#include "terrapod/terrain/terrain_config.h"

namespace terrapod {

Vec6 SlopeBias(const SensorFrame& frame, const Posture& feet, const TerrainConfig& config,
               const Vec6& previous, double dt) noexcept;

}  // namespace terrapod
