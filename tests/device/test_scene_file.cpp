// Scene files: every primitive parses into surfaces with stable ids; poses follow the documented
// conventions; bad files give Error::input naming the file and the JSON path.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/mesh_file.hpp"
#include "device/sim/scene/pose.hpp"
#include "device/sim/scene/rig_pose.hpp"
#include "scene_test_util.hpp"

namespace helix::sim {
namespace {

using test::scene_error;
using test::scene_from_text;
using ::testing::HasSubstr;

TEST(SceneFile, EveryPrimitiveBecomesNamedSurfacesWithStableIds) {
  test::TempDir dir;
  dir.write("tri.obj",
            "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n");
  const std::string path = dir.write("s.json", R"({
    "schema": "helixscan.scene/1", "name": "all", "description": "every primitive",
    "materials": {"white": {"reflectivity": 0.9}, "gloss": {"reflectivity": 0.05, "specular": 0.1, "lobe_deg": 3}},
    "objects": [
      {"name": "room", "type": "room", "min_m": [-5, -0.575, -5], "max_m": [5, 2.5, 5], "material": "white",
       "floor_material": {"reflectivity": 0.3}},
      {"name": "board", "type": "plane", "center_m": [2, 0, 0], "normal": [-1, 0, 0], "up": [0, 1, 0],
       "size_m": [0.8, 0.6], "material": "gloss"},
      {"name": "crate", "type": "box", "size_m": [1, 2, 3], "pose": {"position_m": [0, 0, -3]}},
      {"name": "drum", "type": "cylinder", "radius_m": 0.2, "height_m": 1, "caps": false},
      {"name": "ball", "type": "sphere", "radius_m": 0.3, "pose": {"position_m": [0, 1, 2]}},
      {"name": "quad", "type": "mesh", "file": "tri.obj", "scale": 2}
    ]})");
  const Scene s = load_scene_file(path);
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.description, "every primitive");
  ASSERT_EQ(s.surfaces.size(), 6u + 1 + 6 + 1 + 1 + 1);
  for (std::size_t i = 0; i < s.surfaces.size(); ++i)
    EXPECT_EQ(s.surfaces[i].id, static_cast<int>(i));
  EXPECT_EQ(s.surfaces[0].name, "room/floor");
  EXPECT_DOUBLE_EQ(s.surfaces[0].material.reflectivity, 0.3);
  EXPECT_DOUBLE_EQ(s.find_surface("room/wall-x+")->material.reflectivity, 0.9);
  const Surface* board = s.find_surface("board");
  ASSERT_NE(board, nullptr);
  EXPECT_EQ(board->material.name, "gloss");
  EXPECT_DOUBLE_EQ(board->material.specular, 0.1);
  EXPECT_DOUBLE_EQ(board->material.lobe_deg, 3);
  EXPECT_NE(s.find_surface("crate/+z"), nullptr);
  EXPECT_NE(s.find_surface("drum/side"), nullptr);
  EXPECT_EQ(s.find_surface("drum/top"), nullptr);  // caps: false
  EXPECT_STREQ(geometry_kind(s.find_surface("ball")->geometry), "sphere");
  const auto& mesh = std::get<TriangleMesh>(s.find_surface("quad")->geometry);
  EXPECT_EQ(mesh.triangles.size(), 2u);           // the quad, fan-triangulated
  EXPECT_DOUBLE_EQ(mesh.vertices_m[2].x(), 2.0);  // scaled
  // Room faces point into the room; box faces point out of the box.
  const auto& floor = std::get<PlaneRect>(s.surfaces[0].geometry);
  EXPECT_NEAR(floor.normal.y(), 1.0, 1e-12);
  EXPECT_NEAR(floor.center_m.y(), -0.575, 1e-12);
  const auto& crate_top = std::get<PlaneRect>(s.find_surface("crate/+y")->geometry);
  EXPECT_NEAR(crate_top.normal.y(), 1.0, 1e-12);
  EXPECT_NEAR(crate_top.center_m.y(), 1.0, 1e-12);
}

TEST(SceneFile, PosesFollowTheDocumentedConventions) {
  // Yaw turns +x towards +z (the azimuth sense), pitch turns +x towards +y, roll is about +x.
  EXPECT_TRUE(rotation_ypr_deg(90, 0, 0).isApprox(
      (Eigen::Matrix3d() << 0, 0, -1, 0, 1, 0, 1, 0, 0).finished(), 1e-12));
  EXPECT_TRUE((rotation_ypr_deg(90, 0, 0) * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((rotation_ypr_deg(0, 90, 0) * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((rotation_ypr_deg(0, 0, 90) * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(rotation_axis_angle_deg(Eigen::Vector3d(0, -2, 0), 90)
                  .isApprox(rotation_ypr_deg(90, 0, 0), 1e-12));

  const Scene s = scene_from_text(R"({"objects": [
    {"name": "c", "type": "cylinder", "radius_m": 0.1, "height_m": 2,
     "pose": {"position_m": [1, 2, 3], "axis": [0, 0, 1], "angle_deg": 90}}]})");
  const auto& side = std::get<CylinderSide>(s.find_surface("c/side")->geometry);
  EXPECT_TRUE(side.axis.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));  // +y turned about +z
  EXPECT_TRUE(side.center_m.isApprox(Eigen::Vector3d(1, 2, 3), 1e-12));
  const auto& top = std::get<Disc>(s.find_surface("c/top")->geometry);
  EXPECT_TRUE(top.center_m.isApprox(Eigen::Vector3d(0, 2, 3), 1e-12));
}

TEST(SceneFile, ErrorsNameTheFileThePathAndTheKey) {
  EXPECT_THAT(scene_error(R"({"objects": [], "colour": 1})"),
              HasSubstr("test.json: at /: unknown key 'colour'"));
  EXPECT_THAT(scene_error(R"({"objects": []})"),
              HasSubstr("at /objects: a scene needs at least one object"));
  EXPECT_THAT(scene_error(R"({"name": "x"})"), HasSubstr("missing key 'objects'"));
  const std::string obj = R"({"objects": [{"type": "sphere", "radius_m": 1}, )";
  EXPECT_THAT(scene_error(obj + R"({"type": "sphere", "radius_m": -1}]})"),
              HasSubstr("at /objects/1/radius_m: expected a number in (0, 10000], got -1"));
  EXPECT_THAT(scene_error(obj + R"({"type": "sphere", "radius": 1}]})"),
              HasSubstr("at /objects/1: unknown key 'radius'"));
  EXPECT_THAT(scene_error(obj + R"({"type": "cone"}]})"),
              HasSubstr("at /objects/1/type: unknown object type 'cone'"));
  EXPECT_THAT(scene_error(obj + R"({"type": "sphere", "radius_m": 1, "material": "steel"}]})"),
              HasSubstr("at /objects/1/material: unknown material 'steel'"));
  EXPECT_THAT(
      scene_error(obj +
                  R"({"type": "sphere", "radius_m": 1, "material": {"reflectivity": 1.5}}]})"),
      HasSubstr("at /objects/1/material/reflectivity: expected a number in [0, 1], got 1.5"));
  EXPECT_THAT(
      scene_error(obj +
                  R"({"type": "plane", "normal": [0, 1, 0], "up": [0, 2, 0], "size_m": [1, 1]}]})"),
      HasSubstr("at /objects/1/up: 'up' must not be parallel to 'normal'"));
  EXPECT_THAT(scene_error(obj + R"({"type": "box", "size_m": [1, 1]}]})"),
              HasSubstr("at /objects/1/size_m: expected an array of 3 positive numbers"));
  EXPECT_THAT(
      scene_error(
          obj +
          R"({"type": "sphere", "radius_m": 1, "pose": {"ypr_deg": [0, 0, 0], "axis": [0, 1, 0]}}]})"),
      HasSubstr("at /objects/1/pose: give either 'ypr_deg' or 'axis'"));
  EXPECT_THAT(scene_error(R"({"objects": [{"name": "a", "type": "sphere", "radius_m": 1},
                                          {"name": "a", "type": "sphere", "radius_m": 2}]})"),
              HasSubstr("at /objects/1/name: duplicate object name 'a'"));
  EXPECT_THAT(scene_error(R"({"objects": [{"name": "a", "type": "sphere", "radius_m": 1}],
                              "reference_beams": [{"direction": [1, 0, 0], "surface": "b", "range_m": 1}]})"),
              HasSubstr("at /reference_beams/0/surface: no surface named 'b'"));
  EXPECT_THAT(scene_error(R"({"schema": "helixscan.scene/2", "objects": []})"),
              HasSubstr("at /schema"));
  EXPECT_THAT(scene_error(R"({"objects": [)"), HasSubstr("test.json: byte "));
  EXPECT_THAT(scene_error(R"({"objects": [{"type": "sphere", "radius_m": 1e400}]})"),
              HasSubstr("test.json: not valid JSON"));
  EXPECT_THAT(
      scene_error(R"({"objects": [{"type": "room", "min_m": [0, 0, 0], "max_m": [1, 0, 1]}]})"),
      HasSubstr("at /objects/0/max_m: every coordinate must exceed 'min_m'"));
}

TEST(SceneFile, ObjReaderTriangulatesAndNamesTheBadLine) {
  const TriangleMesh m = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf -5 -4 -3 -2\nf 1/1 2/2 5/3\n", "m.obj");
  EXPECT_EQ(m.vertices_m.size(), 5u);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_EQ(m.triangles[2], (std::array<std::uint32_t, 3>{0, 1, 4}));
  auto err = [](const std::string& text) {
    try {
      parse_obj(text, "m.obj");
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::input);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(err("v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
              HasSubstr("m.obj:3: face vertex index 3 is outside 1..2"));
  EXPECT_THAT(err("v 0 0 x\n"), HasSubstr("m.obj:1: vertex coordinate 'x'"));
  EXPECT_THAT(err("v 0 0 0\n"), HasSubstr("m.obj: OBJ file has no faces"));
  EXPECT_THAT(err("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"),
              HasSubstr("m.obj:4: a face needs at least 3"));
}

TEST(SceneFile, MeshesLoadFromPlyToo) {
  test::TempDir dir;
  dir.write("tri.ply",
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  const Scene s = load_scene_file(dir.write("s.json", R"({"objects": [
      {"name": "quad", "type": "mesh", "file": "tri.ply", "pose": {"position_m": [2, 0, 0]}}]})"));
  const auto& mesh = std::get<TriangleMesh>(s.surfaces[0].geometry);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_TRUE(mesh.vertices_m[2].isApprox(Eigen::Vector3d(3, 1, 0)));
  try {
    load_scene_file(dir.write("t.json", R"({"objects": [{"type": "mesh", "file": "tri.stl"}]})"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("tri.stl: mesh files must be Wavefront OBJ (.obj) or PLY (.ply)"));
  }
}

TEST(SceneFile, LoadSceneTakesABuiltinNameOrAFile) {
  EXPECT_EQ(load_scene("flat-board").source, "builtin:flat-board");
  test::TempDir dir;
  const std::string path =
      dir.write("mine.json", R"({"objects": [{"type": "sphere", "radius_m": 1}]})");
  const Scene s = load_scene(path);
  EXPECT_EQ(s.name, "mine");  // defaults to the file's stem
  EXPECT_EQ(s.source, path);
  try {
    load_scene("no-such-scene");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_THAT(e.what(), HasSubstr("flat-board"));  // lists the built-in names
  }
  EXPECT_THROW(load_builtin_scene("mine"), Error);
}

// `simulate --pose`: the scene seen from a rig standing 1 m along +x, turned 90° (x towards z):
// a point of the scene at the rig's position is the scan frame's origin, the scene's +z its +x.
TEST(RigPose, PlaceRigExpressesTheSceneInTheRigsFrame) {
  const Pose rig = parse_rig_pose("1,0,0,90,0,0");
  EXPECT_TRUE(rig.rotate(Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  Scene scene;
  scene.surfaces.push_back({0, "s", "s", Sphere{Eigen::Vector3d(1, 0, 2), 0.5}, {}});
  scene.reference_beams.push_back({});
  const Scene seen = place_rig(scene, rig);
  EXPECT_TRUE(std::get<Sphere>(seen.surfaces[0].geometry).center_m.isApprox(Eigen::Vector3d(2, 0, 0), 1e-12));
  EXPECT_TRUE(seen.reference_beams.empty());
  EXPECT_EQ(place_rig(scene, "").reference_beams.size(), 1u);  // no pose: the scene as it is
  EXPECT_THROW(parse_rig_pose("1,2,3"), Error);
  EXPECT_THROW(parse_rig_pose("1,2,3,4,5,x"), Error);
  EXPECT_THROW(parse_rig_pose("0,0,0,400,0,0"), Error);
}

}  // namespace
}  // namespace helix::sim
