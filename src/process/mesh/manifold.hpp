#pragma once
/// Clean-up of a mesh whose vertices may be shared by cells that are one point (coincident
/// cells welded into one vertex): no triangle with a repeated vertex or zero area, and every
/// vertex the centre of one fan of triangles (vertex-manifold).

#include <cstddef>

#include "core/mesh.hpp"

namespace helix::process {

/// Removes the triangles with a repeated vertex or zero area (in the vertices' float
/// coordinates), then, at each vertex whose triangles form more than one fan (sets joined by
/// edges through the vertex — a "bowtie"), the triangles of all but its largest fan (the first
/// of equal ones), again until every vertex has one fan. Keeps the triangles' order; returns how
/// many it removed.
std::size_t make_vertex_manifold(Mesh& mesh);

}  // namespace helix::process
