#include "process/register/oriented_points.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unordered_map>

#include "process/fixed_blocks.hpp"
#include "process/register/voxel_key.hpp"

namespace helix::process {

const ParamTable<NormalOptions>& NormalOptions::params() {
  static const ParamTable<NormalOptions> table = [] {
    using O = NormalOptions;
    ParamTable<O> t("normals");
    t.integer("window_half_cells", "normal-window", "cells", &O::window_half_cells, 1, 5,
              "half width of the grid window whose points fit each normal (1: 3 x 3 cells)");
    t.real("max_neighbour_m", "normal-max-neighbour", "m", &O::max_neighbour_m, 1e-4, 10.0,
           "grid neighbours farther than this from the cell belong to another surface");
    t.integer("min_neighbours", "normal-min-points", "", &O::min_neighbours, 3, 121,
              "points of the window (the cell included) needed for a normal");
    t.real("max_flatness", "normal-max-flatness", "", &O::max_flatness, 0.0, 1.0,
           "smallest over middle eigenvalue of the window's covariance above which the cell "
           "is not on a surface (edges, noise) and gets no normal");
    return t;
  }();
  return table;
}

namespace {

struct GridXyz {
  std::span<const double> x, y, z;
  std::span<const std::uint8_t> valid, noisy;
  bool usable(std::size_t k) const { return valid[k] && (noisy.empty() || !noisy[k]); }
  Eigen::Vector3d at(std::size_t k) const { return {x[k], y[k], z[k]}; }
};

// The cell `dr` rows and `dc` columns from k (grid neighbours, across a helix seam), or npos.
std::size_t offset_cell(const Grid& g, std::size_t k, int dr, int dc) {
  for (int i = 0; i < std::abs(dr) && k != Grid::npos; ++i) k = dr > 0 ? g.down(k) : g.up(k);
  if (k == Grid::npos || dc == 0) return k;
  const auto step = static_cast<std::size_t>(std::abs(dc));
  return dc > 0 ? g.right(k, step) : g.left(k, step);
}

// The normal of cell k from its window, or false when the window is no surface.
bool window_normal(const Grid& g, const GridXyz& c, std::size_t k, const NormalOptions& o,
                   Eigen::Vector3d& normal) {
  const Eigen::Vector3d p = c.at(k);
  const double max_d2 = o.max_neighbour_m * o.max_neighbour_m;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int n = 0;
  const int h = o.window_half_cells;
  for (int dr = -h; dr <= h; ++dr)
    for (int dc = -h; dc <= h; ++dc) {
      const std::size_t q = offset_cell(g, k, dr, dc);
      if (q == Grid::npos || !c.usable(q)) continue;
      const Eigen::Vector3d d = c.at(q) - p;  // about the cell: no cancellation far away
      if (d.squaredNorm() > max_d2) continue;
      sum += d;
      outer += d * d.transpose();
      ++n;
    }
  if (n < o.min_neighbours) return false;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d cov = outer / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  if (!(lambda[1] > 0) || lambda[0] > o.max_flatness * lambda[1]) return false;
  normal = eig.eigenvectors().col(0);
  if (normal.dot(p) > 0) normal = -normal;  // towards the scanner at the origin
  return true;
}

}  // namespace

OrientedPoints oriented_points_from_grid(const Grid& grid, const NormalOptions& options) {
  NormalOptions::params().validate(options);
  const GridXyz c{grid.get<double>(channel::kXM), grid.get<double>(channel::kYM),
                  grid.get<double>(channel::kZM), grid.get<std::uint8_t>(channel::kValid),
                  grid.find<std::uint8_t>(channel::kNoisy)};
  const FixedBlocks blocks = FixedBlocks::of_rows(grid.rows(), grid.cols());
  std::vector<OrientedPoints> parts(blocks.count());
  for_each_block(blocks, [&](std::size_t b, std::size_t r0, std::size_t r1) {
    OrientedPoints& part = parts[b];
    for (std::size_t k = r0 * grid.cols(); k < r1 * grid.cols(); ++k) {
      Eigen::Vector3d n;
      if (!c.usable(k) || !window_normal(grid, c, k, options, n)) continue;
      part.positions_m.push_back(c.at(k));
      part.normals.push_back(n);
    }
  });
  OrientedPoints out;
  std::size_t total = 0;
  for (const auto& p : parts) total += p.size();
  out.positions_m.reserve(total);
  out.normals.reserve(total);
  for (const auto& p : parts) {  // block order: the grid order
    out.positions_m.insert(out.positions_m.end(), p.positions_m.begin(), p.positions_m.end());
    out.normals.insert(out.normals.end(), p.normals.begin(), p.normals.end());
  }
  return out;
}

OrientedPoints voxel_downsample(const OrientedPoints& points, double voxel_m) {
  struct Sum {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    int count = 0;
  };
  std::unordered_map<VoxelKey, std::size_t, VoxelKeyHash> slot;
  std::vector<Sum> sums;
  slot.reserve(points.size() / 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [it, fresh] = slot.try_emplace(voxel_key(points.positions_m[i], voxel_m), sums.size());
    if (fresh) sums.emplace_back();
    Sum& s = sums[it->second];
    s.p += points.positions_m[i];
    s.n += points.normals[i];
    ++s.count;
  }
  OrientedPoints out;
  out.positions_m.reserve(sums.size());
  out.normals.reserve(sums.size());
  for (const Sum& s : sums) {
    const double norm = s.n.norm();
    if (!(norm > 1e-6 * s.count)) continue;  // opposite normals cancel: no surface
    out.positions_m.push_back(s.p / s.count);
    out.normals.push_back(s.n / norm);
  }
  return out;
}

OrientedPoints transformed(const OrientedPoints& points, const Eigen::Isometry3d& T) {
  OrientedPoints out;
  out.positions_m.resize(points.size());
  out.normals.resize(points.size());
  const Eigen::Matrix3d R = T.linear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.positions_m[i] = T * points.positions_m[i];
    out.normals[i] = R * points.normals[i];
  }
  return out;
}

}  // namespace helix::process
