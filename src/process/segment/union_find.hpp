#pragma once
/// Disjoint sets over grid indices (path halving, union by size): connected components over an
/// organized grid need no neighbour search, only the links between neighbouring cells.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstdint>
#include <vector>

namespace helix::process {

class UnionFind {
 public:
  /// n singletons, set up in parallel: a scan-sized union-find is 8 bytes a cell to write.
  explicit UnionFind(std::size_t n) : parent_(n), size_(n) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::size_t{1} << 16),
                      [&](const tbb::blocked_range<std::size_t>& cells) {
                        for (std::size_t k = cells.begin(); k < cells.end(); ++k) {
                          parent_[k] = static_cast<std::uint32_t>(k);
                          size_[k] = 1;
                        }
                      });
  }
  std::uint32_t find(std::uint32_t a) {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  /// find() without shortening paths: safe from many threads at once while nothing unites.
  std::uint32_t root(std::uint32_t a) const {
    while (parent_[a] != a) a = parent_[a];
    return a;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }
  /// Makes `a` a set of its own again — for reuse over a changing subset of the cells without
  /// clearing (and re-touching) all n entries: reset every cell of the subset before uniting.
  void reset(std::uint32_t a) {
    parent_[a] = a;
    size_[a] = 1;
  }
  /// Size of the set whose root is `root`.
  std::uint32_t size_of_root(std::uint32_t root) const { return size_[root]; }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

}  // namespace helix::process
