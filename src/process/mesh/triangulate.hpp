#pragma once
/// Triangulation on the organized grid (3.3.2.4, Eqs. 3.32–3.34): for each sampled cell (i,j) the
/// triangles (i,j)–(i,j+s)–(i+1,j+s) and (i,j)–(i+1,j+s)–(i+1,j), each edge kept only when shorter
/// than its per-tour threshold, so no triangle bridges a depth discontinuity. No neighbour search.

#include <span>
#include <string>

#include "core/grid.hpp"
#include "core/mesh.hpp"
#include "core/params.hpp"
#include "process/preprocess/resolution.hpp"
#include "process/stage.hpp"

namespace helix::process {

struct TriangulateOptions {
  int stepsize = 1;  ///< s: every s-th column of each tour is a vertex (the thesis: 50, 100)
  /// "scan" (the default): an edge is kept by what the scan shows — the incidence it implies
  /// (at most max_incidence_deg) within the measured range noise; "thesis": Eqs. 3.32–3.34 with
  /// the three constants below and min_edge_angle_deg.
  std::string thresholds = "scan";
  double max_incidence_deg = 75;  ///< scan: steepest surface (angle of normal to beam) meshed
  double noise_sigmas = 3;        ///< scan: range-difference allowance, in σ of a difference
  double horconst = 1;            ///< Eq. 3.32 (the thesis also shows 1.5)
  double verconst = 1;            ///< Eq. 3.33 (the thesis also shows 1.2)
  double diaconst = 1;            ///< Eq. 3.34 (the thesis also shows 1.5)
  /// thesis, beyond the thesis: an edge closer than this to the beam through its midpoint is a
  /// depth jump (or hopelessly grazing), never meshed. 0 = the thesis' thresholds alone.
  double min_edge_angle_deg = 10;

  static const ParamTable<TriangulateOptions>& params();
};

/// Triangles over the cells whose column is a multiple of the stepsize (docs/processing.md
/// "Triangulation"). The horizontal
/// neighbour of the last such column of a helix tour is the next tour's first (the next sampled
/// cell along the helix: k+s when s divides the columns); other grids stay within the row.
/// Invalid and noisy (channel `noisy`, when present) cells make no triangle.
///
/// thresholds "scan": with δ the angle between the beams through a and b, r the nearer one's
/// range and σ the scan's range noise (measure_scan_scale), the edge is kept when
/// |r(a) − r(b)|² ≤ (tan(max_incidence) · r · δ)² + min(noise_sigmas · √2 · σ, 4 · r · δ)² — a
/// surface seen at up to max_incidence, or a step no larger than the noise; a larger depth jump
/// never is. Cells on one
/// beam (δ below a tenth of the scan's beam step, e.g. a tilting scanner's axis) within that
/// noise are one point: one vertex (the first cell's position); triangles left with a repeated
/// vertex or zero area are dropped, and so are all but the largest fan at a vertex whose
/// triangles would form several (make_vertex_manifold), so the mesh is vertex-manifold (a cell
/// whose triangles were all dropped stays a vertex of none).
///
/// thresholds "thesis": an edge a→b (a the earlier cell) is kept when |a−b| < resolution(tour of a)
/// · range(a) / r̄(tour of a) · const, so an edge shared by two triangles is judged once, and it
/// makes an angle of at least min_edge_angle_deg with the beam through its midpoint (a depth jump
/// runs along the beam). `res` comes from tour_resolutions with the same stepsize; a tour without
/// an entry makes no triangle. Vertices are the used cells in grid order (Mesh::vertex_cell),
/// triangles wind counter-clockwise seen from the sensor (origin). Throws Error::usage for invalid
/// options, a tour in `res` outside the grid, missing x/y/z/valid.
Mesh triangulate(const Grid& grid, std::span<const TourResolution> res,
                 const TriangulateOptions& options = {});

/// The pipeline's "triangulate" stage: the report's "mesh" section.
const StageDef& triangulate_stage();

}  // namespace helix::process
