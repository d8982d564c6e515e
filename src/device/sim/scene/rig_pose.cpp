#include "device/sim/scene/rig_pose.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace helix::sim {

Pose parse_rig_pose(std::string_view text) {
  if (text.empty()) return {};
  std::vector<double> v;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string_view field = text.substr(start, comma - start);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    double x = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), x);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size() || !std::isfinite(x))
      throw Error::usage("--pose", "expected x,y,z,yaw,pitch,roll (m, deg), got '" +
                                       std::string(text) + "'");
    v.push_back(x);
    start = comma + 1;
  }
  if (v.size() != 6)
    throw Error::usage("--pose", "expected 6 numbers x,y,z,yaw,pitch,roll (m, deg), got " +
                                     std::to_string(v.size()));
  for (std::size_t i = 3; i < 6; ++i)
    if (std::abs(v[i]) > 360)
      throw Error::usage("--pose", "angles are degrees within [-360, 360]");
  Pose pose;
  pose.position_m = {v[0], v[1], v[2]};
  pose.rotation = rotation_ypr_deg(v[3], v[4], v[5]);
  return pose;
}

void transform(SurfaceGeometry& g, const Pose& pose) {
  if (auto* p = std::get_if<PlaneRect>(&g)) {
    p->center_m = pose.apply(p->center_m);
    p->normal = pose.rotate(p->normal);
    p->up = pose.rotate(p->up);
  } else if (auto* d = std::get_if<Disc>(&g)) {
    d->center_m = pose.apply(d->center_m);
    d->normal = pose.rotate(d->normal);
  } else if (auto* s = std::get_if<Sphere>(&g)) {
    s->center_m = pose.apply(s->center_m);
  } else if (auto* c = std::get_if<CylinderSide>(&g)) {
    c->center_m = pose.apply(c->center_m);
    c->axis = pose.rotate(c->axis);
  } else if (auto* m = std::get_if<TriangleMesh>(&g)) {
    for (auto& v : m->vertices_m) v = pose.apply(v);
  }
}

Scene place_rig(Scene scene, const Pose& rig) {
  const bool identity = rig.position_m.isZero(0) && rig.rotation.isIdentity(0);
  if (identity) return scene;
  Pose inverse;  // p_rig = Rᵀ·(p_scene − t)
  inverse.rotation = rig.rotation.transpose();
  inverse.position_m = -(inverse.rotation * rig.position_m);
  for (Surface& s : scene.surfaces) transform(s.geometry, inverse);
  scene.reference_beams.clear();
  return scene;
}

Scene place_rig(Scene scene, std::string_view rig_pose_text) {
  return place_rig(std::move(scene), parse_rig_pose(rig_pose_text));
}

}  // namespace helix::sim
