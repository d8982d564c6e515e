#include "app/register_run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <ostream>

#include "app/map_ply.hpp"
#include "core/error.hpp"
#include "core/params_json.hpp"
#include "io/file_util.hpp"
#include "io/sensors/pose_files.hpp"
#include "io/sensors/uos3d_reader.hpp"
#include "process/register/oriented_points.hpp"
#include "app/report.hpp"
#include "app/scan_run.hpp"

namespace helix::app {

namespace {

namespace fs = std::filesystem;

struct LoadedScan {
  std::string path, format;
  std::size_t cells = 0, valid = 0, noisy = 0;
  process::OrientedPoints points;
};

// A scan as `helixscan process` reads it (preprocessed when raw; the noise stage on request),
// then its points with normals from the grid.
LoadedScan load_scan(const RegisterRequest& r, const std::string& path) {
  process::PipelineOptions pipeline;
  pipeline.stages = {process::Stage::preprocess};
  if (r.noise) pipeline.stages = {process::Stage::preprocess, process::Stage::resolution,
                                  process::Stage::noise};
  const ProcessedScan scan = process_scan({path, r.rig}, pipeline);
  const Grid& grid = scan.grid();
  LoadedScan out;
  out.path = path;
  out.format = scan.input.format;
  out.cells = grid.size();
  for (const std::uint8_t v : grid.get<std::uint8_t>(channel::kValid)) out.valid += v != 0;
  for (const std::uint8_t v : grid.find<std::uint8_t>(channel::kNoisy)) out.noisy += v != 0;
  out.points = process::oriented_points_from_grid(grid, r.registration.normals);
  return out;
}

Eigen::Isometry3d isometry(const io::Pose16& T) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = T[static_cast<std::size_t>(4 * r + c)];
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  // The nearest rotation: pose files carry rounded matrices.
  out.linear() = Eigen::Quaterniond(Eigen::Matrix3d(m.topLeftCorner<3, 3>())).normalized().toRotationMatrix();
  out.translation() = m.topRightCorner<3, 1>();
  return out;
}

io::Pose16 pose16(const Eigen::Isometry3d& T) {
  io::Pose16 out{};
  const Eigen::Matrix4d m = T.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(4 * r + c)] = m(r, c);
  return out;
}

std::vector<Eigen::Isometry3d> initial_poses(const RegisterRequest& r) {
  std::vector<Eigen::Isometry3d> poses;
  if (!r.init_poses.empty() && r.uos_poses)
    throw Error::usage("--init-poses", "give either a pose file or --uos-poses, not both");
  if (!r.init_poses.empty()) {
    for (const io::Pose16& T : io::read_kitti_poses(r.init_poses)) poses.push_back(isometry(T));
    if (poses.size() != r.inputs.size())
      throw Error::input(r.init_poses, std::to_string(poses.size()) + " poses for " +
                                           std::to_string(r.inputs.size()) + " scans");
  } else if (r.uos_poses) {
    for (const std::string& in : r.inputs) {
      const std::string pose = io::uos3d_pose_path(in);
      if (pose == in || !fs::is_regular_file(pose))
        throw Error::input(in, "--uos-poses: no 3DTK pose file " + pose + " beside the scan");
      poses.push_back(isometry(io::read_uos3d_pose(pose).T_world_scan()));
    }
  }
  return poses;
}

nlohmann::ordered_json matrix_json(const Eigen::Isometry3d& T) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const double v : pose16(T)) a.push_back(v);
  return a;
}

nlohmann::ordered_json difference_json(const process::PoseDifference& d) {
  return {{"rotation_deg", d.rotation_deg}, {"translation_mm", d.translation_m * 1e3}};
}

nlohmann::ordered_json fit_json(const process::PairFit& f) {
  return {{"fitness", f.fitness},
          {"rmse_mm", f.rmse_m * 1e3},
          {"plane_rmse_mm", f.plane_rmse_m * 1e3},
          {"pairs", f.pairs}};
}

void write_text(const std::string& path, const std::string& text) {
  io::write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

// The fit, RMSE and iterations poses.json gives a scan: those of its registration onto the scan
// before it, the fit under the final poses.
const process::PairRegistration* sequential_pair(const process::RegistrationResult& res,
                                                 std::size_t scan) {
  for (const auto& p : res.pairs)
    if (p.sequential && p.source == scan) return &p;
  return nullptr;
}

nlohmann::ordered_json poses_json(const RegisterRequest& r, const process::RegistrationResult& res) {
  nlohmann::ordered_json scans = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.inputs.size(); ++k) {
    const process::PairRegistration* p = sequential_pair(res, k);
    scans.push_back({{"input", r.inputs[k]},
                     {"T_world_scan", matrix_json(res.T_world_scan[k])},
                     {"fitness", p ? p->final_fit.fitness : 1.0},
                     {"rmse_mm", p ? p->final_fit.rmse_m * 1e3 : 0.0},
                     {"iterations", p ? p->icp.iterations : 0}});
  }
  return {{"schema", "helixscan.poses/1"}, {"frame", "first scan"}, {"scans", scans}};
}

}  // namespace

nlohmann::ordered_json run_registration(const RegisterRequest& r) {
  const auto t_start = std::chrono::steady_clock::now();
  if (r.inputs.size() < 2) throw Error::usage("register", "needs two scans or more");
  r.registration.validate();
  process::MapOptions::params().validate(r.map);
  const std::vector<Eigen::Isometry3d> init = initial_poses(r);

  auto t = std::chrono::steady_clock::now();
  std::vector<LoadedScan> loaded;
  std::vector<process::OrientedPoints> points;
  for (const std::string& in : r.inputs) {
    loaded.push_back(load_scan(r, in));
    points.push_back(loaded.back().points);
  }
  const double read_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  const process::RegistrationResult res = process::register_scans(points, init, r.registration);
  const double register_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  const process::MergedMap map = process::integrate_scans(points, res.T_world_scan, r.map);
  const double integrate_ms = ms_since(t);

  t = std::chrono::steady_clock::now();
  const fs::path dir(r.output_dir);
  std::error_code ec;
  fs::create_directories(dir / "3dtk", ec);
  if (ec) throw Error::device(r.output_dir, "cannot create the output folder: " + ec.message());
  const std::string poses_path = (dir / "poses.json").string();
  const std::string kitti_path = (dir / "poses.kitti.txt").string();
  const std::string map_path = (dir / "map.ply").string();
  const std::string report_path = (dir / "report.json").string();
  write_text(poses_path, poses_json(r, res).dump(2) + "\n");
  std::string kitti, frames_list;
  for (std::size_t k = 0; k < r.inputs.size(); ++k) {
    const io::Pose16 T = pose16(res.T_world_scan[k]);
    kitti += io::kitti_pose_line(T) + "\n";
    const std::string stem = (dir / "3dtk" / fmt::format("scan{:03}", k)).string();
    write_text(stem + ".pose", io::uos3d_pose_text(io::uos3d_pose_from(T)));
    write_text(stem + ".frames", io::uos3d_frames_line(T));
  }
  write_text(kitti_path, kitti);
  write_map_ply(map_path, map);
  const double write_ms = ms_since(t);

  nlohmann::ordered_json report;
  report["schema"] = "helixscan.registration/1";
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const LoadedScan& s : loaded)
    inputs.push_back({{"path", s.path},
                      {"format", s.format},
                      {"cells", s.cells},
                      {"valid", s.valid},
                      {"noisy", s.noisy},
                      {"points_with_normals", s.points.size()}});
  report["inputs"] = inputs;
  report["initial_poses"] = !r.init_poses.empty() ? r.init_poses : r.uos_poses ? "3dtk .pose" : "identity";
  report["parameters"] = {{"registration", process::RegistrationOptions::params().to_json(r.registration)},
                          {"normals", process::NormalOptions::params().to_json(r.registration.normals)},
                          {"icp", process::IcpOptions::params().to_json(r.registration.icp)},
                          {"pose_graph", process::PoseGraphOptions::params().to_json(r.registration.graph)},
                          {"map", process::MapOptions::params().to_json(r.map)}};
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (const auto& p : res.pairs)
    pairs.push_back({{"target", p.target},
                     {"source", p.source},
                     {"kind", p.sequential ? "sequential" : "overlap"},
                     {"iterations", p.icp.iterations},
                     {"converged", p.icp.converged},
                     {"icp", fit_json(p.icp.fit)},
                     {"final", fit_json(p.final_fit)},
                     {"disagreement_before_graph", difference_json(p.chain_disagreement)},
                     {"disagreement_after_graph", difference_json(p.final_disagreement)}});
  report["pairs"] = pairs;
  if (res.graph_ran)
    report["pose_graph"] = {{"edges", res.pairs.size()},
                            {"iterations", res.graph.iterations},
                            {"initial_error", res.graph.initial_error},
                            {"final_error", res.graph.final_error}};
  else
    report["pose_graph"] = nullptr;
  report["map"] = {{"points", map.points.size()}, {"voxel_mm", r.map.voxel_mm}};
  report["outputs"] = {{"poses", poses_path},
                       {"kitti", kitti_path},
                       {"3dtk", (dir / "3dtk").string()},
                       {"map", map_path},
                       {"report", report_path}};
  report["timing_ms"] = {{"read", read_ms},
                         {"register", register_ms},
                         {"integrate", integrate_ms},
                         {"write", write_ms},
                         {"total", ms_since(t_start)}};
  write_text(report_path, report.dump(2) + "\n");
  return report;
}

std::string describe_registration(const nlohmann::ordered_json& report) {
  std::string s;
  const auto& pairs = report.at("pairs");
  for (const auto& p : pairs)
    s += fmt::format("scan {} → {} ({}): fitness {:.3f}, RMSE {:.1f} mm, {} iterations\n",
                     p.at("source").get<int>(), p.at("target").get<int>(),
                     p.at("kind").get<std::string>(), p.at("final").at("fitness").get<double>(),
                     p.at("final").at("rmse_mm").get<double>(), p.at("iterations").get<int>());
  s += fmt::format("map: {} points", report.at("map").at("points").get<std::size_t>());
  for (const auto& item : report.at("outputs").items()) {
    s += '\n';
    s += item.value().get<std::string>();
  }
  return s;
}

}  // namespace helix::app
