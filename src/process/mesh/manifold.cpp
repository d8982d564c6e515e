#include "process/mesh/manifold.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

namespace helix::process {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

bool degenerate(const Triangle& t, const Mesh& m) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const auto& a = m.vertices_m[t[0]];
  const auto& b = m.vertices_m[t[1]];
  const auto& c = m.vertices_m[t[2]];
  const double ux = double(b[0]) - a[0], uy = double(b[1]) - a[1], uz = double(b[2]) - a[2];
  const double vx = double(c[0]) - a[0], vy = double(c[1]) - a[1], vz = double(c[2]) - a[2];
  const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  return nx * nx + ny * ny + nz * nz == 0;
}

/// Smallest-root union-find over the few triangles around one vertex.
std::uint32_t root(std::vector<std::uint32_t>& parent, std::uint32_t a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

/// Marks in `drop` the triangles around vertices with more than one fan; returns how many.
std::size_t mark_extra_fans(const Mesh& m, std::vector<std::uint8_t>& drop) {
  const std::size_t nv = m.vertex_count();
  std::vector<std::uint32_t> first(nv + 1, 0);
  for (const Triangle& t : m.triangles)
    for (const std::uint32_t v : t) ++first[v + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<std::uint32_t> around(first.back()), fill(first.begin(), first.end() - 1);
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (const std::uint32_t v : m.triangles[t]) around[fill[v]++] = t;

  std::size_t marked = 0;
  std::vector<std::uint32_t> parent, size;
  for (std::uint32_t v = 0; v < nv; ++v) {
    const std::uint32_t begin = first[v], count = first[v + 1] - begin;
    if (count < 2) continue;
    parent.resize(count);
    std::iota(parent.begin(), parent.end(), 0u);
    // Two triangles of v are in one fan when they share a second vertex: an edge through v.
    for (std::uint32_t a = 0; a < count; ++a)
      for (std::uint32_t b = a + 1; b < count; ++b) {
        const Triangle& ta = m.triangles[around[begin + a]];
        const Triangle& tb = m.triangles[around[begin + b]];
        bool shared = false;
        for (const std::uint32_t p : ta)
          if (p != v && (p == tb[0] || p == tb[1] || p == tb[2])) shared = true;
        if (!shared) continue;
        const std::uint32_t ra = root(parent, a), rb = root(parent, b);
        if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    size.assign(count, 0);
    for (std::uint32_t a = 0; a < count; ++a) ++size[root(parent, a)];
    const auto largest =
        static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
    if (size[largest] == count) continue;
    for (std::uint32_t a = 0; a < count; ++a)
      if (root(parent, a) != largest && !drop[around[begin + a]]) {
        drop[around[begin + a]] = 1;
        ++marked;
      }
  }
  return marked;
}

std::size_t remove_marked(Mesh& m, const std::vector<std::uint8_t>& drop) {
  std::size_t out = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (!drop[t]) m.triangles[out++] = m.triangles[t];
  const std::size_t removed = m.triangles.size() - out;
  m.triangles.resize(out);
  return removed;
}

}  // namespace

std::size_t make_vertex_manifold(Mesh& mesh) {
  std::vector<std::uint8_t> drop(mesh.triangle_count(), 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    drop[t] = degenerate(mesh.triangles[t], mesh);
  std::size_t removed = remove_marked(mesh, drop);
  // Removing a fan's triangles can split a fan of one of their other vertices: repeat until
  // none is split (the count only falls, so this ends).
  for (;;) {
    drop.assign(mesh.triangle_count(), 0);
    if (mark_extra_fans(mesh, drop) == 0) break;
    removed += remove_marked(mesh, drop);
  }
  return removed;
}

}  // namespace helix::process
