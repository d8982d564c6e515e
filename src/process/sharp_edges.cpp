#include "process/sharp_edges.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace helix::process {

namespace {

constexpr std::size_t kBlock = std::size_t{1} << 15;  // triangles per parallel block

Eigen::Vector3d position(const Mesh& m, std::uint32_t v) {
  const auto& p = m.vertices_m[v];
  return {p[0], p[1], p[2]};
}

}  // namespace

SharpFeatures find_sharp_features(const Mesh& mesh, double angle_rad) {
  if (!(angle_rad > 0 && angle_rad < std::numbers::pi))
    throw Error::usage("sharp edges",
                       "angle " + std::to_string(angle_rad) + " rad, expected one in (0, π)");
  const std::size_t nv = mesh.vertex_count(), nt = mesh.triangle_count();
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t)
      if (v >= nv)
        throw Error::usage("sharp edges", "triangle vertex " + std::to_string(v) + " of only " +
                                              std::to_string(nv) + " vertices");

  // Unit normals in float (12 bytes a triangle, not 24: the 0.5 rad test needs no more), zero
  // for a degenerate triangle.
  using Normal = Eigen::Vector3f;
  std::vector<Normal> normal(nt);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nt, kBlock), [&](const auto& range) {
    for (std::size_t t = range.begin(); t < range.end(); ++t) {
      const auto& tri = mesh.triangles[t];
      const Eigen::Vector3d a = position(mesh, tri[0]);
      const Eigen::Vector3d n = (position(mesh, tri[1]) - a).cross(position(mesh, tri[2]) - a);
      const double len = n.norm();
      normal[t] = len > 0 ? Normal((n / len).cast<float>()) : Normal::Zero();
    }
  });

  // Vertex → triangles (counting sort: compressed rows), each entry with the triangle's two other
  // vertices, so the edge test below reads one contiguous row per vertex instead of fetching
  // every neighbouring triangle from the mesh (a random access each: most of this stage's time).
  // Placing at first[v]++ leaves first[v] at the start of v + 1's row; one shift back restores it.
  struct Around {
    std::uint32_t triangle;
    std::array<std::uint32_t, 2> others;
  };
  std::vector<std::uint32_t> first(nv + 1, 0);
  std::vector<Around> around(3 * nt);
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t) ++first[v + 1];
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const auto id = static_cast<std::uint32_t>(t);
    around[first[tri[0]]++] = {id, {tri[1], tri[2]}};
    around[first[tri[1]]++] = {id, {tri[2], tri[0]}};
    around[first[tri[2]]++] = {id, {tri[0], tri[1]}};
  }
  for (std::size_t v = nv; v > 0; --v) first[v] = first[v - 1];
  first[0] = 0;

  // Each edge of triangle t against every later triangle around one of its ends that also holds
  // the other end; in fixed blocks of triangles (parallel), joined in block order and sorted, so
  // the result is the same for any thread count.
  const auto cos_limit = static_cast<float>(std::cos(angle_rad));
  const std::size_t blocks = (nt + kBlock - 1) / kBlock;
  std::vector<std::vector<std::array<std::uint32_t, 2>>> found(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t block) {
    auto& edges = found[block];
    for (std::size_t t = block * kBlock; t < std::min(nt, (block + 1) * kBlock); ++t) {
      if (normal[t].isZero()) continue;
      const auto& tri = mesh.triangles[t];
      const std::uint32_t a = tri[0], b = tri[1], c = tri[2];
      auto test = [&](const Around& other, std::uint32_t p, std::uint32_t q) {
        const Normal& n = normal[other.triangle];
        if (!n.isZero() && normal[t].dot(n) < cos_limit)
          edges.push_back({std::min(p, q), std::max(p, q)});
      };
      auto holds = [](const Around& other, std::uint32_t v) {
        return other.others[0] == v || other.others[1] == v;
      };
      // Edges (a, b) and (c, a) in one scan of a's row, (b, c) in b's: two rows, not three.
      for (std::uint32_t i = first[a]; i < first[a + 1]; ++i) {
        const Around& other = around[i];
        if (other.triangle <= t) continue;
        if (holds(other, b)) test(other, a, b);
        if (holds(other, c)) test(other, c, a);
      }
      for (std::uint32_t i = first[b]; i < first[b + 1]; ++i) {
        const Around& other = around[i];
        if (other.triangle > t && holds(other, c)) test(other, b, c);
      }
    }
  });
  SharpFeatures f;
  for (const auto& edges : found) f.edges.insert(f.edges.end(), edges.begin(), edges.end());
  std::sort(f.edges.begin(), f.edges.end());
  f.edges.erase(std::unique(f.edges.begin(), f.edges.end()), f.edges.end());

  std::vector<std::uint8_t> degree(nv, 0);
  for (const auto& e : f.edges)
    for (const std::uint32_t v : e)
      if (degree[v] < 255) ++degree[v];
  for (std::size_t v = 0; v < nv; ++v)
    if (degree[v] >= 3) f.corners.push_back(static_cast<std::uint32_t>(v));
  return f;
}

void mark_sharp_features(Mesh& mesh, double angle_rad) {
  SharpFeatures f = find_sharp_features(mesh, angle_rad);
  mesh.sharp_edges = std::move(f.edges);
  mesh.corners = std::move(f.corners);
}

}  // namespace helix::process
