#pragma once
/// Checks of a mesh's soundness, independent of how it was made: degenerate triangles, vertices
/// sharing one position, edge- and vertex-manifoldness, and overlapping triangles. A single
/// viewpoint's mesh whose triangles' projections onto the sphere of directions do not overlap
/// cannot intersect itself (an intersection is a point of both, seen in one direction), so the
/// overlap of those projections (the gnomonic projection about one triangle's direction; strict
/// overlap, triangles sharing a vertex skipped, as Open3D's check does) bounds self-intersection.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>
#include <vector>

#include "core/mesh.hpp"

namespace helix::test {

struct MeshSoundness {
  std::size_t repeated_vertex = 0;        ///< triangles using one vertex twice
  std::size_t zero_area = 0;              ///< triangles of zero area (float coordinates)
  std::size_t shared_positions = 0;       ///< vertices at the position of an earlier vertex
  std::size_t non_manifold_edges = 0;     ///< edges of more than two triangles
  std::size_t non_manifold_vertices = 0;  ///< vertices whose triangles form more than one fan
  std::size_t overlapping_pairs = 0;      ///< triangle pairs, no vertex shared, seen overlapping
};

inline Eigen::Vector3d position(const Mesh& m, std::uint32_t v) {
  return {m.vertices_m[v][0], m.vertices_m[v][1], m.vertices_m[v][2]};
}

namespace detail {

/// Whether triangles a and b, projected about direction c, overlap with positive area.
inline bool overlap(const Mesh& m, const std::array<std::uint32_t, 3>& a,
                    const std::array<std::uint32_t, 3>& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = c.unitOrthogonal(), w = c.cross(u);
  auto project = [&](const std::array<std::uint32_t, 3>& t, std::array<Eigen::Vector2d, 3>& out) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d p = position(m, t[static_cast<std::size_t>(i)]);
      const double d = p.dot(c);
      if (!(d > 0)) return false;
      out[static_cast<std::size_t>(i)] = {p.dot(u) / d, p.dot(w) / d};
    }
    return true;
  };
  std::array<Eigen::Vector2d, 3> pa, pb;
  if (!project(a, pa) || !project(b, pb)) return false;
  double scale = 0;
  for (const auto& p : pa) scale = std::max(scale, (p - pa[0]).norm());
  const double eps = 1e-9 * std::max(scale, 1e-12);
  auto separated = [&](const std::array<Eigen::Vector2d, 3>& t) {
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector2d d =
          t[static_cast<std::size_t>((e + 1) % 3)] - t[static_cast<std::size_t>(e)];
      const Eigen::Vector2d n(-d.y(), d.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : pa) amin = std::min(amin, n.dot(p)), amax = std::max(amax, n.dot(p));
      for (const auto& p : pb) bmin = std::min(bmin, n.dot(p)), bmax = std::max(bmax, n.dot(p));
      const double tol = eps * n.norm();
      if (amax <= bmin + tol || bmax <= amin + tol) return true;
    }
    return false;
  };
  return !separated(pa) && !separated(pb);
}

}  // namespace detail

inline MeshSoundness check_mesh(const Mesh& m) {
  MeshSoundness s;
  std::map<std::array<float, 3>, std::uint32_t> at;
  for (std::uint32_t v = 0; v < m.vertex_count(); ++v)
    if (!at.emplace(m.vertices_m[v], v).second) ++s.shared_positions;

  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  std::vector<std::vector<std::uint32_t>> around(m.vertex_count());
  for (std::uint32_t t = 0; t < m.triangle_count(); ++t) {
    const auto& tr = m.triangles[t];
    if (tr[0] == tr[1] || tr[1] == tr[2] || tr[0] == tr[2]) {
      ++s.repeated_vertex;
      continue;
    }
    const Eigen::Vector3d a = position(m, tr[0]), b = position(m, tr[1]), c = position(m, tr[2]);
    if ((b - a).cross(c - a).squaredNorm() == 0) ++s.zero_area;
    for (int e = 0; e < 3; ++e) {
      const auto p = tr[static_cast<std::size_t>(e)], q = tr[static_cast<std::size_t>((e + 1) % 3)];
      ++edges[{std::min(p, q), std::max(p, q)}];
      around[p].push_back(t);
    }
  }
  for (const auto& [e, n] : edges) s.non_manifold_edges += n > 2;
  for (std::uint32_t v = 0; v < m.vertex_count(); ++v) {
    const auto& ts = around[v];
    if (ts.size() < 2) continue;
    std::vector<std::size_t> parent(ts.size());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    auto root = [&](std::size_t a) {
      while (parent[a] != a) a = parent[a];
      return a;
    };
    for (std::size_t a = 0; a < ts.size(); ++a)
      for (std::size_t b = a + 1; b < ts.size(); ++b) {
        int shared = 0;
        for (const auto p : m.triangles[ts[a]])
          for (const auto q : m.triangles[ts[b]]) shared += p == q && p != v;
        if (shared) parent[root(a)] = root(b);
      }
    std::set<std::size_t> fans;
    for (std::size_t a = 0; a < ts.size(); ++a) fans.insert(root(a));
    s.non_manifold_vertices += fans.size() > 1;
  }

  // Candidate pairs: triangles whose directions fall in a common cell of ~0.6° of the unit cube.
  constexpr double kCell = 0.01;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells;
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (x + 200) * 160000 + (y + 200) * 400 + (z + 200);
  };
  for (std::uint32_t t = 0; t < m.triangle_count(); ++t) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto v : m.triangles[t]) {
      const Eigen::Vector3d d = position(m, v).normalized() / kCell;
      lo = lo.cwiseMin(d);
      hi = hi.cwiseMax(d);
    }
    const Eigen::Vector3d flo = lo.array().floor(), fhi = hi.array().floor();
    for (auto x = static_cast<std::int64_t>(flo.x()); x <= static_cast<std::int64_t>(fhi.x()); ++x)
      for (auto y = static_cast<std::int64_t>(flo.y()); y <= static_cast<std::int64_t>(fhi.y());
           ++y)
        for (auto z = static_cast<std::int64_t>(flo.z()); z <= static_cast<std::int64_t>(fhi.z());
             ++z)
          cells[key(x, y, z)].push_back(t);
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> found;
  for (const auto& [k, ts] : cells)
    for (std::size_t i = 0; i < ts.size(); ++i)
      for (std::size_t j = i + 1; j < ts.size(); ++j) {
        const auto& a = m.triangles[ts[i]];
        const auto& b = m.triangles[ts[j]];
        bool share = false;
        for (const auto p : a) share = share || p == b[0] || p == b[1] || p == b[2];
        if (share || found.count({ts[i], ts[j]})) continue;
        const Eigen::Vector3d c =
            (position(m, a[0]) + position(m, a[1]) + position(m, a[2])).normalized();
        if (detail::overlap(m, a, b, c)) found.insert({ts[i], ts[j]});
      }
  s.overlapping_pairs = found.size();
  return s;
}

}  // namespace helix::test
