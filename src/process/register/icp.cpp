#include "process/register/icp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "process/fixed_blocks.hpp"

namespace helix::process {

const ParamTable<IcpOptions>& IcpOptions::params() {
  static const ParamTable<IcpOptions> table = [] {
    using O = IcpOptions;
    ParamTable<O> t("icp");
    t.real("coarse_voxel_m", "icp-voxel", "m", &O::coarse_voxel_m, 1e-3, 10.0,
           "voxel of ICP's coarsest level; each further level halves it");
    t.integer("levels", "icp-levels", "", &O::levels, 1, 8,
              "coarse-to-fine levels (3: voxels 10, 5, 2.5 cm)");
    t.real("coarse_distance_m", "icp-coarse-distance", "m", &O::coarse_distance_m, 1e-3, 100.0,
           "correspondence distance at the coarsest level: farther pairs are ignored");
    t.real("fine_distance_m", "icp-fine-distance", "m", &O::fine_distance_m, 1e-4, 100.0,
           "correspondence distance at the finest level (geometric steps between); fitness "
           "and RMSE are measured at it");
    t.integer("max_iterations", "icp-iterations", "", &O::max_iterations, 1, 1000,
              "iterations per level at most");
    t.choice("kernel", "icp-kernel", &O::kernel, {"tukey", "huber", "none"},
             "robust kernel on the point-to-plane residual");
    t.real("kernel_scale", "icp-kernel-scale", "", &O::kernel_scale, 1e-3, 10.0,
           "kernel width (Tukey's c, Huber's k) as a fraction of the level's correspondence "
           "distance");
    t.real("converged_rotation_rad", "icp-converged-rotation", "rad", &O::converged_rotation_rad,
           0.0, 1.0, "a level ends when an iteration turns the pose less than this ...");
    t.real("converged_translation_m", "icp-converged-translation", "m",
           &O::converged_translation_m, 0.0, 1.0, "... and moves it less than this");
    return t;
  }();
  return table;
}

double IcpOptions::voxel_m(int level) const {
  return coarse_voxel_m / std::pow(2.0, level);
}

double IcpOptions::distance_m(int level) const {
  if (levels <= 1) return fine_distance_m;
  const double f = static_cast<double>(level) / (levels - 1);
  return coarse_distance_m * std::pow(fine_distance_m / coarse_distance_m, f);
}

ScanPyramid::ScanPyramid(const OrientedPoints& points, const IcpOptions& options) {
  IcpOptions::params().validate(options);
  for (int l = 0; l < options.levels; ++l) {
    auto level = std::make_unique<Level>();
    level->points = voxel_downsample(points, options.voxel_m(l));
    level->tree = std::make_unique<PointTree>(level->points.positions_m);
    levels_.push_back(std::move(level));
  }
}

Eigen::Isometry3d exp_motion(const Vector6d& xi) {
  const Eigen::Vector3d omega = xi.head<3>();
  const double angle = omega.norm();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (angle > 0) T.linear() = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
  T.translation() = xi.tail<3>();
  return T;
}

namespace {

constexpr std::size_t kBlockPoints = 2048;

// The normal equations of one block of pairs, summed in point order.
struct Normals {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  double plane2 = 0.0, point2 = 0.0;
  std::size_t pairs = 0;

  void add(const Normals& o) {
    H += o.H;
    g += o.g;
    plane2 += o.plane2;
    point2 += o.point2;
    pairs += o.pairs;
  }
};

enum class Kernel { tukey, huber, none };

Kernel kernel_of(const std::string& name) {
  if (name == "tukey") return Kernel::tukey;
  if (name == "huber") return Kernel::huber;
  return Kernel::none;
}

// IRLS weight of residual r for a kernel of width c.
double kernel_weight(Kernel k, double r, double c) {
  const double a = std::abs(r);
  switch (k) {
    case Kernel::tukey: {
      if (a >= c) return 0.0;
      const double u = 1.0 - (r / c) * (r / c);
      return u * u;
    }
    case Kernel::huber:
      return a <= c ? 1.0 : c / a;
    case Kernel::none:
      break;
  }
  return 1.0;
}

// Pairs every source point (moved by T) with its nearest target point within `distance_m` and
// sums the weighted normal equations of residual r = n·(T·p − q) for a motion (ω, v) on the left:
// ∂r/∂ω = (T·p) × n, ∂r/∂v = n. Blocks in parallel, summed in block order.
Normals accumulate(const OrientedPoints& source, const ScanPyramid::Level& target,
                   const Eigen::Isometry3d& T, double distance_m, Kernel kernel, double c) {
  const FixedBlocks blocks{source.size(), kBlockPoints};
  std::vector<Normals> parts(blocks.count());
  const double max_d2 = distance_m * distance_m;
  for_each_block(blocks, [&](std::size_t b, std::size_t i0, std::size_t i1) {
    Normals& s = parts[b];
    for (std::size_t i = i0; i < i1; ++i) {
      const Eigen::Vector3d p = T * source.positions_m[i];
      std::uint32_t j = 0;
      double d2 = 0;
      if (!target.tree->nearest(p, j, d2) || d2 > max_d2) continue;
      const Eigen::Vector3d& n = target.points.normals[j];
      const double r = n.dot(p - target.points.positions_m[j]);
      const double w = kernel_weight(kernel, r, c);
      ++s.pairs;
      s.plane2 += r * r;
      s.point2 += d2;
      if (w <= 0) continue;
      Vector6d J;
      J.head<3>() = p.cross(n);
      J.tail<3>() = n;
      s.H.selfadjointView<Eigen::Lower>().rankUpdate(J, w);
      s.g += w * r * J;
    }
  });
  Normals total;
  for (const Normals& p : parts) total.add(p);
  total.H = total.H.selfadjointView<Eigen::Lower>();  // the upper triangle from the lower
  return total;
}

}  // namespace

PairFit evaluate_fit(const OrientedPoints& source, const ScanPyramid::Level& target,
                     const Eigen::Isometry3d& T, double distance_m) {
  const Normals s = accumulate(source, target, T, distance_m, Kernel::none, distance_m);
  PairFit fit;
  fit.pairs = s.pairs;
  const auto pairs = static_cast<double>(s.pairs);
  if (source.size() > 0) fit.fitness = pairs / static_cast<double>(source.size());
  if (s.pairs > 0) {
    fit.rmse_m = std::sqrt(s.point2 / pairs);
    fit.plane_rmse_m = std::sqrt(s.plane2 / pairs);
    // σ² of the residuals, kept from zero for noise-free data.
    const double sigma2 = std::max(s.plane2 / pairs, 1e-8);
    fit.information = s.H / sigma2;
  }
  return fit;
}

IcpResult icp(const ScanPyramid& source, const ScanPyramid& target, const Eigen::Isometry3d& T_init,
              const IcpOptions& options) {
  IcpOptions::params().validate(options);
  if (source.level_count() != options.levels || target.level_count() != options.levels)
    throw Error::usage("icp", "the scans were prepared with another number of levels");
  const Kernel kernel = kernel_of(options.kernel);
  IcpResult result;
  Eigen::Isometry3d T = T_init;
  for (int l = 0; l < options.levels; ++l) {
    const double distance = options.distance_m(l);
    const double c = options.kernel_scale * distance;
    result.converged = false;
    for (int it = 0; it < options.max_iterations; ++it) {
      const Normals s = accumulate(source.level(l).points, target.level(l), T, distance, kernel, c);
      if (s.pairs < 6) break;  // nothing to align at this distance
      const Eigen::LDLT<Matrix6d> ldlt(s.H);
      if (ldlt.info() != Eigen::Success) break;
      const Vector6d xi = ldlt.solve(-s.g);
      if (!xi.allFinite()) break;
      T = exp_motion(xi) * T;
      ++result.iterations;
      if (xi.head<3>().norm() < options.converged_rotation_rad &&
          xi.tail<3>().norm() < options.converged_translation_m) {
        result.converged = true;
        break;
      }
    }
  }
  // Re-orthonormalise once: many small products drift from a rotation by rounding.
  T.linear() = Eigen::Quaterniond(T.rotation()).normalized().toRotationMatrix();
  result.T_target_source = T;
  const int last = options.levels - 1;
  result.fit =
      evaluate_fit(source.level(last).points, target.level(last), T, options.distance_m(last));
  return result;
}

}  // namespace helix::process
