#include "process/register/pose_graph.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <string>

#include "core/error.hpp"

namespace helix::process {

const ParamTable<PoseGraphOptions>& PoseGraphOptions::params() {
  static const ParamTable<PoseGraphOptions> table = [] {
    using O = PoseGraphOptions;
    ParamTable<O> t("pose graph");
    t.integer("max_iterations", "graph-iterations", "", &O::max_iterations, 0, 1000,
              "Gauss-Newton iterations of the pose graph at most (0: no global refinement)");
    t.real("converged_step", "graph-converged-step", "", &O::converged_step, 0.0, 1.0,
           "the pose graph stops when no pose moves by more than this (rad or m) in a step");
    return t;
  }();
  return table;
}

namespace {

Eigen::Vector3d log_rotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

double weighted(const Vector6d& e, const Matrix6d& omega) {
  return e.dot(omega * e);
}

double total_error(const std::vector<Eigen::Isometry3d>& T, const std::vector<PoseEdge>& edges) {
  double sum = 0;
  for (const PoseEdge& e : edges) sum += weighted(edge_error(e, T[e.i], T[e.j]), e.information);
  return sum;
}

// ∂e/∂ξ of a motion exp(ξ) on the left of pose `which` (numerical, central differences: the
// graphs are small and the SE(3) Jacobians so stay the definition's).
Matrix6d edge_jacobian(const PoseEdge& edge, const Eigen::Isometry3d& Ti,
                       const Eigen::Isometry3d& Tj, bool of_i) {
  constexpr double h = 1e-6;
  Matrix6d J;
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d[k] = h;
    const Eigen::Isometry3d plus = exp_motion(d), minus = exp_motion(-d);
    const Vector6d ep = of_i ? edge_error(edge, plus * Ti, Tj) : edge_error(edge, Ti, plus * Tj);
    const Vector6d em = of_i ? edge_error(edge, minus * Ti, Tj) : edge_error(edge, Ti, minus * Tj);
    J.col(k) = (ep - em) / (2 * h);
  }
  return J;
}

}  // namespace

Vector6d edge_error(const PoseEdge& edge, const Eigen::Isometry3d& Ti, const Eigen::Isometry3d& Tj) {
  const Eigen::Isometry3d E = Ti.inverse() * Tj * edge.T_i_j.inverse();
  Vector6d e;
  e.head<3>() = log_rotation(E.rotation());
  e.tail<3>() = E.translation();
  return e;
}

PoseGraphResult optimize_pose_graph(const std::vector<Eigen::Isometry3d>& initial,
                                    const std::vector<PoseEdge>& edges,
                                    const PoseGraphOptions& options) {
  PoseGraphOptions::params().validate(options);
  const std::size_t n = initial.size();
  for (const PoseEdge& e : edges)
    if (e.i >= n || e.j >= n || e.i == e.j)
      throw Error::usage("pose graph", "edge " + std::to_string(e.i) + "-" + std::to_string(e.j) +
                                           " between scans that are not two of the " +
                                           std::to_string(n));
  PoseGraphResult result;
  result.T_world_scan = initial;
  std::vector<Eigen::Isometry3d>& T = result.T_world_scan;
  result.initial_error = total_error(T, edges);
  result.final_error = result.initial_error;
  if (n < 2 || edges.empty()) return result;
  const auto dim = static_cast<Eigen::Index>(6 * (n - 1));  // scan 0 is fixed
  for (int it = 0; it < options.max_iterations; ++it) {
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);
    for (const PoseEdge& e : edges) {
      const Vector6d err = edge_error(e, T[e.i], T[e.j]);
      const std::size_t idx[2] = {e.i, e.j};
      const Matrix6d J[2] = {edge_jacobian(e, T[e.i], T[e.j], true),
                             edge_jacobian(e, T[e.i], T[e.j], false)};
      for (int a = 0; a < 2; ++a) {
        if (idx[a] == 0) continue;
        const auto ra = static_cast<Eigen::Index>(6 * (idx[a] - 1));
        b.segment<6>(ra) += J[a].transpose() * e.information * err;
        for (int c = 0; c < 2; ++c) {
          if (idx[c] == 0) continue;
          const auto rc = static_cast<Eigen::Index>(6 * (idx[c] - 1));
          const Matrix6d block = J[a].transpose() * e.information * J[c];
          for (int r = 0; r < 6; ++r)
            for (int q = 0; q < 6; ++q) triplets.emplace_back(ra + r, rc + q, block(r, q));
        }
      }
    }
    Eigen::SparseMatrix<double> H(dim, dim);
    H.setFromTriplets(triplets.begin(), triplets.end());  // duplicates are summed
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
    if (solver.info() != Eigen::Success) break;  // a scan without edges: nothing to solve
    const Eigen::VectorXd dx = solver.solve(-b);
    if (solver.info() != Eigen::Success || !dx.allFinite()) break;
    for (std::size_t k = 1; k < n; ++k)
      T[k] = exp_motion(dx.segment<6>(static_cast<Eigen::Index>(6 * (k - 1)))) * T[k];
    ++result.iterations;
    if (dx.cwiseAbs().maxCoeff() < options.converged_step) break;
  }
  result.final_error = total_error(T, edges);
  return result;
}

}  // namespace helix::process
