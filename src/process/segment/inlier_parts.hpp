#pragma once
// Internal to find_environment(): the connected parts of one RANSAC attempt's inliers over the
// grid's links, and which of them count for the plane's size.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "process/fixed_blocks.hpp"
#include "process/segment/segment_cells.hpp"
#include "process/segment/union_find.hpp"

namespace helix::process::detail {

using CellList = std::vector<std::uint32_t>;  ///< grid indices, ascending

/// The parts that count: the largest, and others of min_piece cells or more that are not a thin
/// strip (σ across ≥ the tolerance) — a strip is where the plane merely crosses another surface.
/// Every pass runs over the inliers in fixed parallel blocks: the same result for any thread
/// count.
class InlierParts {
 public:
  /// `inliers` ascending. Sets `inlier` (all 0) for exactly them: the caller clears it again.
  /// `uf` and `part_of` are the scan-wide union-find and part index (all −1), reused across
  /// attempts; clear() restores part_of.
  InlierParts(const Cells& c, const CellList& inliers, std::vector<std::uint8_t>& inlier,
              UnionFind& uf, std::vector<std::int32_t>& part_of, std::size_t min_piece, double tol);

  std::uint32_t largest_size() const { return largest_size_; }
  /// Whether the i-th inlier lies in a part that counts.
  bool kept_at(std::size_t i) const {
    const std::uint32_t root = root_[i];
    return root == largest_ ||
           (part_of_[root] >= 0 && part_kept_[static_cast<std::size_t>(part_of_[root])]);
  }
  /// Every stride-th kept cell's point in grid order, at most `most` of them.
  std::vector<Eigen::Vector3d> kept_points(std::size_t most) const;
  /// Leaves part_of as it was found.
  void clear();

 private:
  void connect(std::vector<std::uint8_t>& inlier);
  void find_parts(std::size_t min_piece);
  void sum_parts(double tol);

  const Cells& c_;
  const CellList& inliers_;
  UnionFind& uf_;
  std::vector<std::int32_t>& part_of_;
  FixedBlocks blocks_;
  CellList root_;  // each inlier's root, once uniting is done: one hop, not a path, per look-up
  std::uint32_t largest_ = 0, largest_size_ = 0;
  CellList part_roots_;
  std::vector<std::uint8_t> part_kept_;
  std::vector<std::size_t> kept_in_;  // kept cells per block
};

}  // namespace helix::process::detail
