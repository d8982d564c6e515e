#pragma once
/// Line fitting and projection (3.3.2.5, Eqs. 3.35–3.41): per object and tour a line in the
/// horizontal (x, z) plane, and each of the object's points moved along its own beam onto it, so a
/// re-meshed flat surface comes out smooth.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/params.hpp"
#include "process/stage.hpp"

namespace helix::process {

struct LineFitOptions {
  /// "orthogonal": total least squares, any orientation; "thesis": z = a0 + a1·x (Eqs. 3.36–3.37),
  /// which cannot describe a line parallel to z (those lines then move no point).
  std::string method = "orthogonal";
  int min_points = 3;        ///< fewer points of an object in a tour: no line
  double max_rms_m = 0.02;   ///< a worse fit is no line (a curved or stray piece): points stay
  double max_shift_m = 0.1;  ///< a point that would move farther (a grazing beam) stays

  static const ParamTable<LineFitOptions>& params();
};

struct TourLine {
  int object = -1, tour = -1;
  /// The thesis' least-squares z = a0 + a1·x (Eqs. 3.36–3.37); NaN where undefined (all x equal).
  double a0 = 0, a1 = 0;
  Eigen::Vector2d point{0, 0};      ///< (x, z) on the line: the points' centroid, metres
  Eigen::Vector2d direction{1, 0};  ///< unit (x, z) direction of the line `method` fitted
  double rms_m = 0;                 ///< RMS orthogonal distance of the points to that line
  std::size_t points = 0;
  bool projected = false;  ///< the line moved points (enough points, rms ≤ max_rms_m, defined)
  std::size_t moved = 0;   ///< points moved onto it
};

struct LineFitResult {
  std::string method;
  std::vector<TourLine> lines;  ///< by tour, then object
  Grid projected;               ///< the grid with x/y/z/range of moved points on their lines
  std::size_t moved_points = 0;
};

/// Fits every object (channel `segment`, id ≥ 0) in every tour from its valid, non-noisy points
/// and moves each along its beam onto the line: (x2, z2) = t·(x1, z1) on the line — Eqs. 3.40–3.41
/// for any line — and y2 = t·y1, range2 = t·range1, so the point stays on its beam.
/// Throws Error::usage for invalid options or a grid without x/y/z/valid/segment.
LineFitResult fit_lines(const Grid& grid, const LineFitOptions& options = {});

/// The pipeline's "line_fit" stage (with the re-mesh of the projected points): the report's
/// "line_fit" section.
const StageDef& line_fit_stage();

}  // namespace helix::process
