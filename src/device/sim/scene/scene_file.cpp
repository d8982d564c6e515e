#include "device/sim/scene/scene_file.hpp"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.hpp"
#include "core/json_read.hpp"
#include "device/sim/scene/json_reader.hpp"
#include "device/sim/scene/mesh_file.hpp"
#include "device/sim/scene/pose.hpp"
#include "device/sim/scene/rig_pose.hpp"
#include "io/file_util.hpp"

namespace helix::sim {

namespace {

using Materials = std::map<std::string, Material>;

Material read_material_body(const JsonReader& r, std::string name) {
  r.expect_object({"reflectivity", "specular", "lobe_deg"});
  Material m;
  m.name = std::move(name);
  m.reflectivity = r.at("reflectivity").number(0, 1);
  if (r.has("specular")) m.specular = r.at("specular").number(0, 1);
  if (r.has("lobe_deg")) m.lobe_deg = r.at("lobe_deg").number(0, 90, true);
  return m;
}

// "material": a name from the scene's "materials", or an inline material object.
Material read_material(const JsonReader& r, const Materials& materials, const std::string& owner) {
  if (r.value().is_string()) {
    const std::string name = r.text();
    auto it = materials.find(name);
    if (it == materials.end()) {
      std::string known;
      for (const auto& [k, v] : materials) known += (known.empty() ? "" : ", ") + k;
      r.fail("unknown material '" + name + "' (defined: " + (known.empty() ? "none" : known) + ")");
    }
    return it->second;
  }
  return read_material_body(r, owner);
}

PlaneRect rect(const Eigen::Vector3d& c, const Eigen::Vector3d& n, const Eigen::Vector3d& up,
               double w, double h) {
  return PlaneRect{c, n, up, w, h};
}

// The six faces of an axis-aligned box in its own frame, normals outward (or inward for a room).
std::vector<std::pair<std::string, PlaneRect>> box_faces(const Eigen::Vector3d& lo,
                                                         const Eigen::Vector3d& hi, bool inward,
                                                         bool room_names) {
  const Eigen::Vector3d c = (lo + hi) / 2, s = hi - lo;
  const double k = inward ? -1.0 : 1.0;
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  auto at = [&](int axis, double side) {
    Eigen::Vector3d p = c;
    p[axis] = side > 0 ? hi[axis] : lo[axis];
    return p;
  };
  std::vector<std::pair<std::string, PlaneRect>> f;
  f.push_back({room_names ? "floor" : "-y", rect(at(1, -1), -k * Y, X, s.z(), s.x())});
  f.push_back({room_names ? "ceiling" : "+y", rect(at(1, 1), k * Y, X, s.z(), s.x())});
  f.push_back({room_names ? "wall-x-" : "-x", rect(at(0, -1), -k * X, Y, s.z(), s.y())});
  f.push_back({room_names ? "wall-x+" : "+x", rect(at(0, 1), k * X, Y, s.z(), s.y())});
  f.push_back({room_names ? "wall-z-" : "-z", rect(at(2, -1), -k * Z, Y, s.x(), s.y())});
  f.push_back({room_names ? "wall-z+" : "+z", rect(at(2, 1), k * Z, Y, s.x(), s.y())});
  return f;
}

struct ObjectContext {
  const Materials& materials;
  const std::string& base_dir;
};

// Appends the surfaces of one object (in its own frame, before its pose) to `out`.
void read_object(const JsonReader& r, const std::string& name, const ObjectContext& ctx,
                 std::vector<Surface>& out) {
  const std::string type = r.at("type").text();
  Material material;
  if (r.has("material")) material = read_material(r.at("material"), ctx.materials, name);
  auto add = [&](std::string surface_name, SurfaceGeometry g, const Material& m) {
    out.push_back(Surface{-1, std::move(surface_name), name, std::move(g), m});
  };
  if (type == "plane") {
    r.expect_object({"type", "name", "material", "pose", "center_m", "normal", "up", "size_m"});
    const Eigen::Vector3d n = r.at("normal").direction();
    const Eigen::Vector3d up_raw = r.at("up").direction();
    const Eigen::Vector3d up = up_raw - up_raw.dot(n) * n;  // keep `up` in the plane
    if (up.norm() < 1e-6) r.at("up").fail("'up' must not be parallel to 'normal'");
    const auto size = r.at("size_m").positive_sizes(2);
    const Eigen::Vector3d c = r.has("center_m") ? r.at("center_m").vec3() : Eigen::Vector3d::Zero();
    add(name, rect(c, n, up.normalized(), size[0], size[1]), material);
  } else if (type == "box" || type == "room") {
    const bool room = type == "room";
    Eigen::Vector3d lo, hi;
    if (room) {
      r.expect_object({"type", "name", "material", "pose", "min_m", "max_m", "floor_material",
                       "ceiling_material"});
      lo = r.at("min_m").vec3();
      hi = r.at("max_m").vec3();
      for (int i = 0; i < 3; ++i)
        if (!(hi[i] > lo[i])) r.at("max_m").fail("every coordinate must exceed 'min_m'");
    } else {
      r.expect_object({"type", "name", "material", "pose", "size_m"});
      const auto s = r.at("size_m").positive_sizes(3);
      hi = Eigen::Vector3d(s[0], s[1], s[2]) / 2;
      lo = -hi;
    }
    for (auto& [face, g] : box_faces(lo, hi, room, room)) {
      Material m = material;
      if (room && face == "floor" && r.has("floor_material"))
        m = read_material(r.at("floor_material"), ctx.materials, name + "/floor");
      if (room && face == "ceiling" && r.has("ceiling_material"))
        m = read_material(r.at("ceiling_material"), ctx.materials, name + "/ceiling");
      add(name + "/" + face, g, m);
    }
  } else if (type == "cylinder") {
    r.expect_object({"type", "name", "material", "pose", "radius_m", "height_m", "caps"});
    const double radius = r.at("radius_m").number(0, 1e4, true);
    const double height = r.at("height_m").number(0, 1e4, true);
    const bool caps = r.has("caps") ? r.at("caps").boolean() : true;
    const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
    add(name + "/side", CylinderSide{Eigen::Vector3d::Zero(), Y, radius, height}, material);
    if (caps) {
      add(name + "/top", Disc{Y * (height / 2), Y, radius}, material);
      add(name + "/bottom", Disc{-Y * (height / 2), -Y, radius}, material);
    }
  } else if (type == "sphere") {
    r.expect_object({"type", "name", "material", "pose", "radius_m"});
    add(name, Sphere{Eigen::Vector3d::Zero(), r.at("radius_m").number(0, 1e4, true)}, material);
  } else if (type == "mesh") {
    r.expect_object({"type", "name", "material", "pose", "file", "scale"});
    const std::filesystem::path file = r.at("file").text();
    const std::string path = file.is_absolute() || ctx.base_dir.empty()
                                 ? file.string()
                                 : (std::filesystem::path(ctx.base_dir) / file).string();
    TriangleMesh mesh = load_mesh_file(path);
    const double scale = r.has("scale") ? r.at("scale").number(0, 1e6, true) : 1.0;
    for (auto& v : mesh.vertices_m) v *= scale;
    add(name, std::move(mesh), material);
  } else {
    r.at("type").fail("unknown object type '" + type +
                      "' (known: plane, box, cylinder, sphere, mesh, room)");
  }
}

}  // namespace

Scene parse_scene(const nlohmann::json& doc, const std::string& source,
                  const std::string& base_dir) {
  const JsonReader r(doc, source);
  r.expect_object({"schema", "name", "description", "materials", "objects", "reference_beams"});
  if (r.has("schema") && r.at("schema").text() != "helixscan.scene/1")
    r.at("schema").fail("expected \"helixscan.scene/1\"");
  Scene scene;
  scene.source = source;
  scene.name = r.has("name") ? r.at("name").text() : std::filesystem::path(source).stem().string();
  if (r.has("description")) scene.description = r.at("description").text();

  Materials materials;
  if (r.has("materials")) {
    const auto m = r.at("materials");
    if (!m.value().is_object()) m.fail("expected an object of named materials");
    for (auto it = m.value().begin(); it != m.value().end(); ++it)
      materials[it.key()] = read_material_body(m.at(it.key().c_str()), it.key());
  }

  const auto objects = r.at("objects");
  objects.expect_array();
  if (objects.size() == 0) objects.fail("a scene needs at least one object");
  std::set<std::string> names;
  const ObjectContext ctx{materials, base_dir};
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto o = objects.at(i);
    if (!o.value().is_object()) o.fail("expected an object");
    const std::string name = o.has("name") ? o.at("name").text() : "object" + std::to_string(i);
    if (name.empty() || name.find('/') != std::string::npos)
      o.at("name").fail("a name must be non-empty and contain no '/'");
    if (!names.insert(name).second) o.at("name").fail("duplicate object name '" + name + "'");
    const Pose pose = o.has("pose") ? read_pose(o.at("pose")) : Pose{};
    const std::size_t first = scene.surfaces.size();
    read_object(o, name, ctx, scene.surfaces);
    for (std::size_t k = first; k < scene.surfaces.size(); ++k)
      transform(scene.surfaces[k].geometry, pose);
  }
  for (std::size_t k = 0; k < scene.surfaces.size(); ++k)
    scene.surfaces[k].id = static_cast<std::int32_t>(k);

  if (r.has("reference_beams")) {
    const auto beams = r.at("reference_beams");
    beams.expect_array();
    for (std::size_t i = 0; i < beams.size(); ++i) {
      const auto b = beams.at(i);
      b.expect_object({"direction", "surface", "range_m"});
      ReferenceBeam beam{b.at("direction").direction(), b.at("surface").text(),
                         b.at("range_m").number(0, 1e4, true)};
      if (!scene.find_surface(beam.surface))
        b.at("surface").fail("no surface named '" + beam.surface + "'");
      scene.reference_beams.push_back(std::move(beam));
    }
  }
  return scene;
}

Scene parse_scene_text(std::string_view text, const std::string& source,
                       const std::string& base_dir) {
  return parse_scene(parse_json(text, source), source, base_dir);
}

Scene load_scene_file(const std::string& path) {
  const std::vector<char> bytes = io::read_file_bytes(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene_text(std::string_view(bytes.data(), bytes.size()), path, dir);
}

}  // namespace helix::sim
