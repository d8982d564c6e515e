#include "process/mesh/sharp_edges.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>

#include "core/error.hpp"
#include "process/fixed_blocks.hpp"
#include "process/stage_params.hpp"

namespace helix::process {

namespace {

constexpr std::size_t kBlock = std::size_t{1} << 15;  // triangles per parallel block

using Normal = Eigen::Vector3f;
using Edge = std::array<std::uint32_t, 2>;
using Triangle = std::array<std::uint32_t, 3>;
using BlockEdges = std::vector<std::vector<Edge>>;

Eigen::Vector3d position(const Mesh& m, std::uint32_t v) {
  const auto& p = m.vertices_m[v];
  return {p[0], p[1], p[2]};
}

void check_inputs(const Mesh& mesh, double angle_rad) {
  if (!(angle_rad > 0 && angle_rad < std::numbers::pi))
    throw Error::usage("sharp edges",
                       "angle " + std::to_string(angle_rad) + " rad, expected one in (0, π)");
  const std::size_t nv = mesh.vertex_count();
  const std::uint32_t highest = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, mesh.triangle_count(), kBlock), std::uint32_t{0},
      [&](const tbb::blocked_range<std::size_t>& range, std::uint32_t most) {
        for (std::size_t t = range.begin(); t < range.end(); ++t)
          for (const std::uint32_t v : mesh.triangles[t]) most = std::max(most, v);
        return most;
      },
      [](std::uint32_t a, std::uint32_t b) { return std::max(a, b); });
  if (mesh.triangle_count() > 0 && highest >= nv)
    throw Error::usage("sharp edges", "triangle vertex " + std::to_string(highest) + " of only " +
                                          std::to_string(nv) + " vertices");
}

// Unit normals in float (12 bytes a triangle, not 24: the 0.5 rad test needs no more), zero for a
// degenerate triangle.
std::vector<Normal> unit_normals(const Mesh& mesh, const FixedBlocks& blocks) {
  std::vector<Normal> normal(mesh.triangle_count());
  for_each_block(blocks, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      const Triangle& tri = mesh.triangles[t];
      const Eigen::Vector3d a = position(mesh, tri[0]);
      const Eigen::Vector3d n = (position(mesh, tri[1]) - a).cross(position(mesh, tri[2]) - a);
      const double len = n.norm();
      normal[t] = len > 0 ? Normal((n / len).cast<float>()) : Normal::Zero();
    }
  });
  return normal;
}

/// Collects sharp edge (p, q) of triangle t against a later triangle `other` sharing it.
struct EdgeTest {
  const std::vector<Normal>& normal;
  float cos_limit;
  void operator()(std::size_t t, std::uint32_t other, std::uint32_t p, std::uint32_t q,
                  std::vector<Edge>& edges) const {
    const Normal& n = normal[other];
    if (!n.isZero() && normal[t].dot(n) < cos_limit)
      edges.push_back({std::min(p, q), std::max(p, q)});
  }
};

// Any mesh: vertex → triangles (counting sort: compressed rows), each entry with the triangle's
// two other vertices, so the edge test reads one contiguous row per vertex instead of fetching
// every neighbouring triangle from the mesh (a random access each: most of this stage's time).
// Each edge of triangle t is tested against every later triangle around one of its ends that
// also holds the other end.
BlockEdges general_edges(const Mesh& mesh, const FixedBlocks& blocks, const EdgeTest& test) {
  const std::size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
  struct Around {
    std::uint32_t triangle;
    std::array<std::uint32_t, 2> others;
  };
  // Placing at first[v]++ leaves first[v] at the start of v + 1's row; one shift back restores it.
  std::vector<std::uint32_t> first(nv + 1, 0);
  std::vector<Around> around(3 * nt);
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t) ++first[v + 1];
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  for (std::size_t t = 0; t < nt; ++t) {
    const Triangle& tri = mesh.triangles[t];
    const auto id = static_cast<std::uint32_t>(t);
    around[first[tri[0]]++] = {id, {tri[1], tri[2]}};
    around[first[tri[1]]++] = {id, {tri[2], tri[0]}};
    around[first[tri[2]]++] = {id, {tri[0], tri[1]}};
  }
  for (std::size_t v = nv; v > 0; --v) first[v] = first[v - 1];
  first[0] = 0;

  BlockEdges found(blocks.count());
  for_each_block(blocks, [&](std::size_t block, std::size_t begin, std::size_t end) {
    auto& edges = found[block];
    for (std::size_t t = begin; t < end; ++t) {
      if (test.normal[t].isZero()) continue;
      const Triangle& tri = mesh.triangles[t];
      const std::uint32_t a = tri[0], b = tri[1], c = tri[2];
      auto holds = [](const Around& other, std::uint32_t v) {
        return other.others[0] == v || other.others[1] == v;
      };
      // Edges (a, b) and (c, a) in one scan of a's row, (b, c) in b's: two rows, not three.
      for (std::uint32_t i = first[a]; i < first[a + 1]; ++i) {
        const Around& other = around[i];
        if (other.triangle <= t) continue;
        if (holds(other, b)) test(t, other.triangle, a, b, edges);
        if (holds(other, c)) test(t, other.triangle, c, a, edges);
      }
      for (std::uint32_t i = first[b]; i < first[b + 1]; ++i) {
        const Around& other = around[i];
        if (other.triangle > t && holds(other, c)) test(t, other.triangle, b, c, edges);
      }
    }
  });
  return found;
}

std::uint32_t lowest(const Triangle& t) {
  return std::min({t[0], t[1], t[2]});
}

// A grid mesh (MeshKind::grid): triangle t with vertices a < b < c shares its edge (b, c) with a
// triangle whose lowest vertex is b — triangulate's lower triangle of the next cell along the
// row, or upper triangle of the cell below — and its diagonal with the other triangle of its own
// cell (lowest vertex a). Its edge (a, b) is found from the triangle that shares it, as that
// one's (b, c). Every pair is tested once, from its earlier triangle. Empty when the triangles
// are not in the order of their lowest vertex.
std::optional<BlockEdges> grid_edges(const Mesh& mesh, const FixedBlocks& blocks,
                                     const EdgeTest& test) {
  const std::size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
  // The triangles whose lowest vertex is v: [from[v], from[v + 1]). Each triangle fills the
  // entries from its predecessor's lowest vertex (exclusive) to its own: disjoint ranges.
  std::vector<std::uint32_t> from(nv + 1);
  std::atomic<bool> ordered{true};
  for_each_block(blocks, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t) {
      const std::uint32_t lo = lowest(mesh.triangles[t]);
      const std::size_t after = t == 0 ? 0 : std::size_t{lowest(mesh.triangles[t - 1])} + 1;
      if (after > std::size_t{lo} + 1) {
        ordered.store(false, std::memory_order_relaxed);
        return;
      }
      for (std::size_t v = after; v <= lo; ++v) from[v] = static_cast<std::uint32_t>(t);
    }
  });
  if (!ordered.load()) return std::nullopt;
  const std::size_t after_last = nt == 0 ? 0 : std::size_t{lowest(mesh.triangles[nt - 1])} + 1;
  for (std::size_t v = after_last; v <= nv; ++v) from[v] = static_cast<std::uint32_t>(nt);

  BlockEdges found(blocks.count());
  for_each_block(blocks, [&](std::size_t block, std::size_t begin, std::size_t end) {
    auto& edges = found[block];
    for (std::size_t t = begin; t < end; ++t) {
      if (test.normal[t].isZero()) continue;
      Triangle v = mesh.triangles[t];
      std::sort(v.begin(), v.end());
      auto holds = [&](std::uint32_t u, std::uint32_t w) {
        const Triangle& o = mesh.triangles[u];
        return o[0] == w || o[1] == w || o[2] == w;
      };
      for (std::uint32_t u = static_cast<std::uint32_t>(t) + 1; u < from[v[0] + 1]; ++u) {
        if (holds(u, v[1])) test(t, u, v[0], v[1], edges);
        if (holds(u, v[2])) test(t, u, v[0], v[2], edges);
      }
      for (std::uint32_t u = from[v[1]]; u < from[v[1] + 1]; ++u)
        if (holds(u, v[2])) test(t, u, v[1], v[2], edges);
    }
  });
  return found;
}

}  // namespace

SharpFeatures find_sharp_features(const Mesh& mesh, double angle_rad, MeshKind kind) {
  check_inputs(mesh, angle_rad);
  const std::size_t nv = mesh.vertex_count();
  const FixedBlocks blocks{mesh.triangle_count(), kBlock};
  const std::vector<Normal> normal = unit_normals(mesh, blocks);
  const EdgeTest test{normal, static_cast<float>(std::cos(angle_rad))};

  // Found in fixed blocks of triangles (parallel), joined in block order and sorted: the same
  // result for any thread count.
  std::optional<BlockEdges> found;
  if (kind == MeshKind::grid) found = grid_edges(mesh, blocks, test);
  if (!found) found = general_edges(mesh, blocks, test);
  SharpFeatures f;
  for (const auto& edges : *found) f.edges.insert(f.edges.end(), edges.begin(), edges.end());
  // Equal pairs are indistinguishable: any sort gives these bytes.
  tbb::parallel_sort(f.edges.begin(), f.edges.end());
  f.edges.erase(std::unique(f.edges.begin(), f.edges.end()), f.edges.end());

  std::vector<std::uint8_t> degree(nv, 0);
  for (const auto& e : f.edges)
    for (const std::uint32_t v : e)
      if (degree[v] < 255) ++degree[v];
  for (std::size_t v = 0; v < nv; ++v)
    if (degree[v] >= 3) f.corners.push_back(static_cast<std::uint32_t>(v));
  return f;
}

void mark_sharp_features(Mesh& mesh, double angle_rad, MeshKind kind) {
  SharpFeatures f = find_sharp_features(mesh, angle_rad, kind);
  mesh.sharp_edges = std::move(f.edges);
  mesh.corners = std::move(f.corners);
}

const ParamTable<SharpFeatureOptions>& SharpFeatureOptions::params() {
  static const ParamTable<SharpFeatureOptions> table = [] {
    ParamTable<SharpFeatureOptions> t("sharp_features");
    t.real("angle_rad", "sharp-angle", "rad", &SharpFeatureOptions::angle_rad, 1e-6, 3.14159,
           "an edge is sharp where its two triangles' normals differ by more than this; corners "
           "are vertices where three or more sharp edges meet");
    return t;
  }();
  return table;
}

namespace {

// Whether each triangle's lowest vertex index is at least the one before's: the order
// triangulate writes a grid mesh in, which cells welded into one vertex (scan thresholds) break.
bool in_lowest_vertex_order(const Mesh& mesh) {
  std::uint32_t last = 0;
  for (const auto& t : mesh.triangles) {
    const std::uint32_t lowest = std::min({t[0], t[1], t[2]});
    if (lowest < last) return false;
    last = lowest;
  }
  return true;
}

void run_sharp_features(StageRun& s) {
  // triangulate's mesh, where only grid neighbours share edges (MeshKind::grid) unless one step
  // spans a whole row or welded cells broke the grid order.
  const MeshKind kind = static_cast<std::size_t>(s.options.triangulate.stepsize) < s.grid.cols() &&
                                in_lowest_vertex_order(*s.result.mesh)
                            ? MeshKind::grid
                            : MeshKind::general;
  mark_sharp_features(*s.result.mesh, s.options.sharp_features.angle_rad, kind);
}

void sharp_features_section(nlohmann::ordered_json& report, const PipelineOptions&,
                            const PipelineResult& r) {
  report["mesh"]["sharp_edges"] = r.mesh->sharp_edges.size();
  report["mesh"]["corners"] = r.mesh->corners.size();
}

}  // namespace

const StageDef& sharp_features_stage() {
  static const StageDef def = [] {
    StageDef d;
    d.stage = Stage::sharp_features;
    d.name = "sharp_features";
    d.help_group = "Sharp edges and corners";
    d.needs = Stage::triangulate;
    d.params = options_at(&PipelineOptions::sharp_features);
    d.run = run_sharp_features;
    d.report = sharp_features_section;
    return d;
  }();
  return def;
}

}  // namespace helix::process
