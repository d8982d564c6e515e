#pragma once
/// Points with unit normals, the input of registration: from an organized grid (normals from the
/// grid neighbourhood, noisy cells left out) and voxel-downsampled for the coarse-to-fine levels.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "core/params.hpp"

namespace helix::process {

/// Parallel arrays: point i is positions_m[i] with unit normal normals[i] (facing the sensor).
struct OrientedPoints {
  std::vector<Eigen::Vector3d> positions_m;
  std::vector<Eigen::Vector3d> normals;

  std::size_t size() const { return positions_m.size(); }
};

/// How the normals come from the grid: a principal-component fit over the (2h+1)² window of grid
/// neighbours, the smallest-variance direction being the normal.
struct NormalOptions {
  int window_half_cells = 1;       ///< h: 1 → the 3 × 3 neighbourhood
  double max_neighbour_m = 0.2;    ///< neighbours farther from the cell are another surface
  int min_neighbours = 4;          ///< valid neighbours (with the cell) needed for a normal
  double max_flatness = 0.5;       ///< λ_min / λ_mid above this: not a surface (no normal)

  static const ParamTable<NormalOptions>& params();
};

/// Every valid cell of `grid` (channels x_m, y_m, z_m, valid) that is not flagged in `noisy` (when
/// the channel exists) and has a normal, in grid order. Rows run in parallel; the result is the
/// same for any thread count. Throws Error::usage for missing channels.
OrientedPoints oriented_points_from_grid(const Grid& grid, const NormalOptions& options = {});

/// One point per occupied voxel of edge `voxel_m`: the mean position and the normalised mean
/// normal of the points inside, in the order the voxels were first met (deterministic).
OrientedPoints voxel_downsample(const OrientedPoints& points, double voxel_m);

/// The points moved by `T`: p ← R·p + t, n ← R·n.
OrientedPoints transformed(const OrientedPoints& points, const Eigen::Isometry3d& T);

}  // namespace helix::process
