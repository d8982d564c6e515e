#pragma once
/// Parallel passes over fixed blocks of [0, n): the blocks do not depend on the thread count, so
/// what is summed per block and merged in block order is the same for any number of threads.

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace helix::process {

struct FixedBlocks {
  std::size_t n = 0;
  std::size_t block = 1;  ///< items per block (the last may have fewer)

  /// Blocks of whole rows of `cols` cells, about `cells` cells each (at least one row).
  static FixedBlocks of_rows(std::size_t rows, std::size_t cols,
                             std::size_t cells = std::size_t{1} << 16) {
    return {rows, std::max<std::size_t>(1, cells / std::max<std::size_t>(1, cols))};
  }

  std::size_t count() const { return (n + block - 1) / block; }
  std::size_t begin(std::size_t b) const { return b * block; }
  std::size_t end(std::size_t b) const { return std::min(n, (b + 1) * block); }
};

/// body(b, begin, end) for every block b, in parallel.
template <class Body>
void for_each_block(const FixedBlocks& blocks, const Body& body) {
  tbb::parallel_for(std::size_t{0}, blocks.count(),
                    [&](std::size_t b) { body(b, blocks.begin(b), blocks.end(b)); });
}

/// Sums by id over one block of cells, in the order the ids were first met: runs of cells share
/// an id, so the last one met is tried first, then a map (bounded for any number of ids).
template <class Sum>
class SumsById {
 public:
  Sum& at(std::int32_t id) {
    if (last_ < sums_.size() && sums_[last_].first == id) return sums_[last_].second;
    const auto [it, fresh] = slot_.try_emplace(id, sums_.size());
    if (fresh) sums_.emplace_back(id, Sum{});
    last_ = it->second;
    return sums_[last_].second;
  }
  const std::vector<std::pair<std::int32_t, Sum>>& sums() const { return sums_; }

 private:
  std::vector<std::pair<std::int32_t, Sum>> sums_;
  std::unordered_map<std::int32_t, std::size_t> slot_;
  std::size_t last_ = 0;
};

}  // namespace helix::process
