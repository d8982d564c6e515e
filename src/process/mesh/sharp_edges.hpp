#pragma once
/// Sharp edges and corners of a mesh (SPEC §4, beyond the thesis): an edge is sharp when the
/// normals of its two triangles differ by more than an angle (0.5 rad), a corner is a vertex where
/// three or more sharp edges meet.

#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh.hpp"
#include "core/params.hpp"
#include "process/stage.hpp"

namespace helix::process {

/// The sharp-feature stage's one parameter (the angle between neighbouring triangles' normals).
struct SharpFeatureOptions {
  double angle_rad = 0.5;  ///< SPEC §4: normals differing by more than 0.5 rad

  static const ParamTable<SharpFeatureOptions>& params();
};

struct SharpFeatures {
  std::vector<std::array<std::uint32_t, 2>> edges;  ///< vertex pairs, first < second, sorted
  std::vector<std::uint32_t> corners;               ///< sorted vertex indices
};

/// Which triangles of a mesh may share an edge.
enum class MeshKind {
  general,  ///< any two: found through a vertex → triangles index
  /// Only grid neighbours, as in a mesh triangulate() made with a stepsize below the grid's
  /// columns: its vertices are numbered in grid order and its triangles come in the order of
  /// their lowest vertex, and of two triangles sharing an edge one has the edge's lower vertex as
  /// its lowest. Each triangle then finds its neighbours among the triangles whose lowest vertex
  /// is one of its own — no index to build. The same features as `general`; a mesh whose
  /// triangles are not in that order is searched as `general`.
  grid,
};

/// Compares the normals of every two triangles sharing an edge. Assumes consistent winding
/// (triangulate's: counter-clockwise seen from the sensor); degenerate triangles have no normal
/// and make no sharp edge. Throws Error::usage for an angle outside (0, π) or a triangle index
/// outside the vertices.
SharpFeatures find_sharp_features(const Mesh& mesh, double angle_rad = 0.5,
                                  MeshKind kind = MeshKind::general);

/// find_sharp_features stored in mesh.sharp_edges and mesh.corners (written to PLY as the
/// `edge` and `corner` elements, docs/formats.md).
void mark_sharp_features(Mesh& mesh, double angle_rad = 0.5, MeshKind kind = MeshKind::general);

/// The pipeline's "sharp_features" stage: "sharp_edges" and "corners" in the report's "mesh".
const StageDef& sharp_features_stage();

}  // namespace helix::process
