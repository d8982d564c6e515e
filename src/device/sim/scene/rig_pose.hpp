#pragma once
/// Where the virtual rig stands in its scene (`simulate --pose x,y,z,yaw,pitch,roll`): the scene,
/// given in its own frame, is re-expressed in the rig's scan frame, so scans from several poses
/// of one scene are related by known rigid motions (registration's ground truth).

#include <string_view>

#include "device/sim/scene/pose.hpp"
#include "device/sim/scene/scene.hpp"

namespace helix::sim {

/// "x,y,z,yaw,pitch,roll": position in metres, then the angles of rotation_ypr_deg in degrees;
/// p_scene = pose.apply(p_rig). Empty text is the identity. Throws Error::usage naming --pose for
/// anything but six comma-separated numbers (angles within ±360°).
Pose parse_rig_pose(std::string_view text);

/// Moves a surface's geometry by `pose` (p ← R·p + t, directions ← R·d).
void transform(SurfaceGeometry& geometry, const Pose& pose);

/// The scene as the rig at `rig_in_scene` sees it: every surface moved by its inverse. The
/// reference beams, designed from the scene's origin, are dropped unless the pose is the identity.
Scene place_rig(Scene scene, const Pose& rig_in_scene);

/// parse_rig_pose, then place_rig.
Scene place_rig(Scene scene, std::string_view rig_pose_text);

}  // namespace helix::sim
