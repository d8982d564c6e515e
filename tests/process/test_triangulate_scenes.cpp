/// Triangulation on the virtual rig's two-boards scenes (Figs. 4.11–4.16) and on the real
/// Kurt3D scans: both faces of each edge meshed, no triangle across an occlusion, no edge longer
/// than its threshold or bridging a depth discontinuity (edge length against range × beam spacing).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <set>

#include "core/acquisition_params.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_device.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/sensors/uos3d_reader.hpp"
#include "process/noise.hpp"
#include "process/preprocess.hpp"
#include "process/resolution.hpp"
#include "process/sharp_edges.hpp"
#include "process/triangulate.hpp"
#include "shared_data.hpp"

namespace helix::process {
namespace {

struct SceneScan {
  Grid grid;
  std::vector<std::string> cell_object;  ///< the object every sample of the cell hit, or ""
};

/// Simulates `scene` (±25° of elevation at 10 000 samples/s), preprocesses it and labels each
/// cell with the object its samples hit (empty where they disagree or a sample was mixed).
SceneScan simulate(const std::string& scene) {
  auto optics =
      std::make_shared<sim::Optics>(sim::load_builtin_scene(scene), default_rig_profile());
  sim::SimOptions so;
  so.keep_truth = true;
  so.threads = 0;
  sim::SimDevice dev(optics, default_rig_profile(), so, sim::Pacing::as_fast_as_possible, scene);
  AcquisitionParams p;
  p.vertical_range_deg = 50;
  p.sampling_time_s =
      sampling_time_for_vertical_range_s(50, p.mirror_speed_deg_min, default_rig_profile());
  dev.open();
  dev.configure(p);
  dev.start();
  std::vector<Sample> samples;
  SampleBlock blk;
  while (dev.read(blk, std::chrono::milliseconds(0)))
    samples.insert(samples.end(), blk.samples.begin(), blk.samples.end());
  const auto& truth = dev.truth();

  SceneScan out;
  out.grid = preprocess(samples, default_rig_profile()).grid;
  const Grid& g = out.grid;
  std::vector<int> surface(g.size(), -2);  // -2 none yet, -3 disagree/mixed
  std::size_t row = 0;
  std::uint32_t last = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    if (s.status & sample_status::kEncoderUnknown) continue;
    if (last != 0 && s.raw_e1 < last) ++row;
    last = s.raw_e1;
    if (s.range_m <= 0) continue;
    int& c = surface[row * g.cols() + (s.raw_e1 - 1)];
    const int id = truth[i].mixed ? -3 : truth[i].surface_id;
    c = c == -2 || c == id ? id : -3;
  }
  out.cell_object.resize(g.size());
  for (std::size_t k = 0; k < g.size(); ++k)
    if (surface[k] >= 0)
      out.cell_object[k] = optics->scene().surfaces[static_cast<std::size_t>(surface[k])].object;
  return out;
}

/// The longest edge of each triangle relative to the range jump it spans.
double max_range_jump(const Grid& g, const Mesh& m, const std::array<std::uint32_t, 3>& t) {
  const auto r = g.get<double>(channel::kRangeM);
  double jump = 0;
  for (int e = 0; e < 3; ++e)
    jump = std::max(jump, std::abs(r[m.vertex_cell[t[static_cast<std::size_t>(e)]]] -
                                   r[m.vertex_cell[t[static_cast<std::size_t>((e + 1) % 3)]]]));
  return jump;
}

class TwoBoards : public ::testing::TestWithParam<const char*> {};

TEST_P(TwoBoards, BothFacesMeshedAndNoTriangleAcrossTheOcclusion) {
  SceneScan scan = simulate(GetParam());
  Grid& g = scan.grid;
  NoiseOptions no;
  mark_noise(g, tour_resolutions(g, 1), no);
  for (const int s : {1, 10, 50}) {
    // A face at incidence θ spreads its points by α·r / cos θ: the boards at 45° meet at 67.5°
    // incidence (1/cos = 2.6), so horconst 3 (Eq. 3.32); the verticals are unaffected.
    TriangulateOptions o;
    o.stepsize = s;
    o.horconst = 3;
    o.diaconst = 3;
    o.verconst = 1.5;
    const Mesh m = triangulate(g, tour_resolutions(g, s), o);
    std::map<std::string, std::size_t> on;
    std::size_t across = 0, at_boards = 0;
    for (const auto& t : m.triangles) {
      std::set<std::string> objects;
      bool unknown = false;
      for (const auto v : t) {
        const std::string& obj = scan.cell_object[m.vertex_cell[v]];
        unknown = unknown || obj.empty();
        objects.insert(obj);
      }
      // The occlusion: a board in front of the room; the two boards touch along their edge.
      if (!unknown && objects.count("room") && objects.size() > 1) ++across;
      if (!unknown && objects.size() == 1) ++on[*objects.begin()];
      // Mixed pixels have no single object: a triangle at a board spans no more than the board's
      // own depth, never the ≥ 1.5 m back to the walls. (The floor seen at grazing incidence has
      // legitimately long vertical edges, so this holds at the boards only.)
      if (objects.count("board-a") || objects.count("board-b")) {
        ++at_boards;
        EXPECT_LT(max_range_jump(g, m, t), 0.5) << GetParam() << " stepsize " << s;
      }
    }
    EXPECT_EQ(across, 0u) << GetParam() << " stepsize " << s;
    EXPECT_GT(at_boards, 0u);
    EXPECT_GT(on["board-a"], s == 50   ? 2u
                             : s == 10 ? 40u
                                       : 400u)
        << GetParam() << " stepsize " << s;
    EXPECT_GT(on["board-b"], s == 50   ? 2u
                             : s == 10 ? 40u
                                       : 400u)
        << GetParam() << " stepsize " << s;
    EXPECT_GT(on["room"], on["board-a"]) << GetParam() << " stepsize " << s;
    if (s != 10) continue;

    // Sharp edges (normals > 0.5 rad apart): along the boards' common edge (x ≈ 1.4 m, z ≈ 0),
    // and hardly anywhere on the flat boards away from it.
    Mesh marked = m;
    mark_sharp_features(marked);
    std::size_t crease = 0, flat = 0, flat_edges = 0;
    auto board_cell = [&](std::uint32_t v) {
      const std::string& obj = scan.cell_object[marked.vertex_cell[v]];
      return obj == "board-a" || obj == "board-b";
    };
    auto near_crease = [&](std::uint32_t v) { return std::abs(marked.vertices_m[v][2]) < 0.06f; };
    auto far_from_crease = [&](std::uint32_t v) {
      return std::abs(marked.vertices_m[v][2]) > 0.1f;
    };
    for (const auto& e : marked.sharp_edges) {
      if (board_cell(e[0]) && board_cell(e[1]) && near_crease(e[0]) && near_crease(e[1])) ++crease;
      if (board_cell(e[0]) && board_cell(e[1]) && far_from_crease(e[0]) && far_from_crease(e[1]))
        ++flat;
    }
    for (const auto& t : marked.triangles)
      for (int e = 0; e < 3; ++e) {
        const auto a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
        flat_edges += board_cell(a) && board_cell(b) && far_from_crease(a) && far_from_crease(b);
      }
    EXPECT_GE(crease, 5u) << GetParam();  // the boards span ~10 tours
    EXPECT_LT(flat * 20, flat_edges) << GetParam() << ": " << flat << " of " << flat_edges;
  }
}

INSTANTIATE_TEST_SUITE_P(Edges, TwoBoards,
                         ::testing::Values("boards-45", "boards-60", "boards-90"));

/// Edges of `m` longer than six times range × nominal beam spacing (+ 1 cm of range scatter).
std::size_t long_edges(const Grid& g, const Mesh& m, int stepsize) {
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const double tilt = io::Uos3dOptions{}.tilt_step_deg * std::numbers::pi / 180;
  const double along = stepsize * g.col_step_rad();
  std::size_t n = 0;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::size_t a = m.vertex_cell[t[static_cast<std::size_t>(e)]];
      const std::size_t b = m.vertex_cell[t[static_cast<std::size_t>((e + 1) % 3)]];
      const Eigen::Vector3d pa(x[a], y[a], z[a]), pb(x[b], y[b], z[b]);
      // Beam spacing: the nominal angle between the two beams (0.5° along a line, 0.517° of tilt
      // between lines); a surface at incidence θ spreads neighbours by r·angle / cos θ. Six
      // times that (θ up to 80°) plus the 1 cm the scanner's ranges scatter; a bridged depth
      // jump is decimetres to metres.
      const bool same_line = a / g.cols() == b / g.cols();
      const double beams =
          same_line ? along : std::hypot(b % g.cols() != a % g.cols() ? along : 0.0, tilt);
      n += (pa - pb).norm() > 6 * std::max(pa.norm(), pb.norm()) * beams + 0.01;
    }
  return n;
}

TEST(RealScans, Kurt3dMeshesNeverBridgeADepthDiscontinuity) {
  HELIX_REQUIRE_SHARED(scan000, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(scan001, "3dtk-kurt3d/scan001.3d");
  for (const std::string& name : {scan000, scan001}) {
    Grid g = io::read_organized_scan(name);
    mark_noise(g, tour_resolutions(g, 1), NoiseOptions{});
    for (const int s : {1, 2}) {
      TriangulateOptions o;  // the thesis' Fig. 3.36 constants
      o.stepsize = s;
      o.horconst = 1.5;
      o.verconst = 1.2;
      o.diaconst = 1.5;
      const auto res = tour_resolutions(g, s);
      const Mesh m = triangulate(g, res, o);
      ASSERT_GT(m.triangle_count(), 10000u) << name;
      EXPECT_EQ(long_edges(g, m, s), 0u) << name << " stepsize " << s;
      // The thesis' thresholds alone do bridge some: a line's mean vertical spacing (Eq. 3.28)
      // includes its depth jumps, so its threshold lets other jumps through.
      o.min_edge_angle_deg = 0;
      EXPECT_GT(long_edges(g, triangulate(g, res, o), s), 0u) << name << " stepsize " << s;
    }
  }
}

}  // namespace
}  // namespace helix::process
