#include "process/register/register_scans.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace helix::process {

const ParamTable<RegistrationOptions>& RegistrationOptions::params() {
  static const ParamTable<RegistrationOptions> table = [] {
    using O = RegistrationOptions;
    ParamTable<O> t("registration");
    t.real("min_overlap", "min-overlap", "", &O::min_overlap, 0.0, 1.0,
           "with three or more scans, a pair that is not consecutive gets a pose-graph edge "
           "when at least this fraction of its points lie within the fine correspondence "
           "distance of the other after the sequential registration");
    return t;
  }();
  return table;
}

void RegistrationOptions::validate() const {
  params().validate(*this);
  NormalOptions::params().validate(normals);
  IcpOptions::params().validate(icp);
  PoseGraphOptions::params().validate(graph);
}

PoseDifference pose_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Isometry3d d = a.inverse() * b;
  return {Eigen::AngleAxisd(d.rotation()).angle() * 180.0 / std::numbers::pi,
          (b.translation() - a.translation()).norm()};
}

namespace {

PoseEdge edge_of(const PairRegistration& p) {
  return {p.target, p.source, p.icp.T_target_source, p.icp.fit.information};
}

PoseDifference disagreement(const PairRegistration& p, const std::vector<Eigen::Isometry3d>& T) {
  return pose_difference(p.icp.T_target_source, T[p.target].inverse() * T[p.source]);
}

}  // namespace

RegistrationResult register_scans(const std::vector<OrientedPoints>& scans,
                                  const std::vector<Eigen::Isometry3d>& T_init,
                                  const RegistrationOptions& options) {
  options.validate();
  const std::size_t n = scans.size();
  if (n < 2) throw Error::usage("register", "needs two scans or more");
  if (!T_init.empty() && T_init.size() != n)
    throw Error::usage("register", std::to_string(T_init.size()) + " initial poses for " +
                                       std::to_string(n) + " scans");
  std::vector<std::unique_ptr<ScanPyramid>> pyramids;
  for (std::size_t k = 0; k < n; ++k) {
    if (scans[k].size() == 0)
      throw Error::usage("register", "scan " + std::to_string(k) + " has no points with normals");
    pyramids.push_back(std::make_unique<ScanPyramid>(scans[k], options.icp));
  }
  auto init_rel = [&](std::size_t i, std::size_t j) {
    return T_init.empty() ? Eigen::Isometry3d::Identity() : Eigen::Isometry3d(T_init[i].inverse() * T_init[j]);
  };

  RegistrationResult result;
  std::vector<Eigen::Isometry3d>& T = result.T_world_scan;
  T.assign(n, Eigen::Isometry3d::Identity());
  for (std::size_t k = 1; k < n; ++k) {
    PairRegistration p;
    p.target = k - 1;
    p.source = k;
    p.icp = icp(*pyramids[k], *pyramids[k - 1], init_rel(k - 1, k), options.icp);
    T[k] = T[k - 1] * p.icp.T_target_source;
    result.pairs.push_back(std::move(p));
  }

  const int fine = options.icp.levels - 1;
  const double fine_distance = options.icp.distance_m(fine);
  if (n >= 3 && options.graph.max_iterations > 0) {
    // Every other pair that overlaps under the chained poses: its own ICP from there.
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) {
        const Eigen::Isometry3d rel = T[i].inverse() * T[j];
        const PairFit overlap = evaluate_fit(pyramids[j]->level(fine).points,
                                             pyramids[i]->level(fine), rel, fine_distance);
        if (overlap.fitness < options.min_overlap) continue;
        PairRegistration p;
        p.target = i;
        p.source = j;
        p.sequential = false;
        p.icp = icp(*pyramids[j], *pyramids[i], rel, options.icp);
        // An ICP that slid off the overlap is no measurement of the pair.
        if (p.icp.fit.fitness < options.min_overlap) continue;
        result.pairs.push_back(std::move(p));
      }
    if (result.pairs.size() > n - 1) {
      std::vector<PoseEdge> edges;
      for (const auto& p : result.pairs) edges.push_back(edge_of(p));
      for (auto& p : result.pairs) p.chain_disagreement = disagreement(p, T);
      result.graph = optimize_pose_graph(T, edges, options.graph);
      result.graph_ran = true;
      T = result.graph.T_world_scan;
    }
  }
  for (auto& p : result.pairs) {
    if (!result.graph_ran) p.chain_disagreement = disagreement(p, T);
    p.final_disagreement = disagreement(p, T);
    p.final_fit = evaluate_fit(pyramids[p.source]->level(fine).points, pyramids[p.target]->level(fine),
                               T[p.target].inverse() * T[p.source], fine_distance);
  }
  return result;
}

}  // namespace helix::process
