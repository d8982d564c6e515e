#include "process/segment/inlier_parts.hpp"

#include <array>

#include "process/segment/plane_fit.hpp"

namespace helix::process::detail {

namespace {
constexpr std::size_t kBlock = std::size_t{1} << 14;  // inliers per parallel block
}

InlierParts::InlierParts(const Cells& c, const CellList& inliers, std::vector<std::uint8_t>& inlier,
                         UnionFind& uf, std::vector<std::int32_t>& part_of, std::size_t min_piece,
                         double tol)
    : c_(c), inliers_(inliers), uf_(uf), part_of_(part_of), blocks_{inliers.size(), kBlock} {
  connect(inlier);
  root_.resize(inliers_.size());
  for_each_block(blocks_, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) root_[i] = uf_.root(inliers_[i]);
  });
  find_parts(min_piece);
  sum_parts(tol);
}

std::vector<Eigen::Vector3d> InlierParts::kept_points(std::size_t most) const {
  std::vector<std::size_t> before(blocks_.count() + 1, 0);
  for (std::size_t b = 0; b < blocks_.count(); ++b) before[b + 1] = before[b] + kept_in_[b];
  const std::size_t stride = before.back() / most + 1;
  std::vector<Eigen::Vector3d> points((before.back() + stride - 1) / stride);
  for_each_block(blocks_, [&](std::size_t b, std::size_t begin, std::size_t end) {
    std::size_t j = before[b];
    for (std::size_t i = begin; i < end; ++i) {
      if (!kept_at(i)) continue;
      if (j % stride == 0) points[j / stride] = c_.point(inliers_[i]);
      ++j;
    }
  });
  return points;
}

void InlierParts::clear() {
  for (const std::uint32_t root : part_roots_) part_of_[root] = -1;
}

// Each inlier flagged and its own set again (one pass), then united over the links. A block's
// inliers are a range of the grid, so links inside it touch only its own sets (united in
// parallel); the few links leaving a block are united afterwards, in order.
void InlierParts::connect(std::vector<std::uint8_t>& inlier) {
  for_each_block(blocks_, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      inlier[inliers_[i]] = 1;
      uf_.reset(inliers_[i]);
    }
  });
  std::vector<std::vector<std::array<std::uint32_t, 2>>> leaving(blocks_.count());
  const Grid& g = c_.grid;
  for_each_block(blocks_, [&](std::size_t b, std::size_t begin, std::size_t end) {
    const std::uint32_t hi = inliers_[end - 1];
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t k = inliers_[i];
      for (const std::size_t j : {(c_.links[k] & kLinkRight) ? g.right(k) : Grid::npos,
                                  (c_.links[k] & kLinkDown) ? g.down(k) : Grid::npos}) {
        if (j == Grid::npos || !inlier[j]) continue;
        const auto kj = static_cast<std::uint32_t>(j);  // j > k ≥ the block's first
        if (kj <= hi)
          uf_.unite(k, kj);
        else
          leaving[b].push_back({k, kj});
      }
    }
  });
  for (const auto& links : leaving)
    for (const auto& [k, j] : links) uf_.unite(k, j);
}

// The largest part (the first in grid order of the largest size), and the others of
// min_piece cells or more, numbered in part_of.
void InlierParts::find_parts(std::size_t min_piece) {
  struct Roots {
    std::uint32_t largest = 0, largest_size = 0;
    CellList others;
  };
  std::vector<Roots> roots(blocks_.count());
  for_each_block(blocks_, [&](std::size_t b, std::size_t begin, std::size_t end) {
    Roots& r = roots[b];
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t k = inliers_[i];
      if (root_[i] != k) continue;
      const std::uint32_t size = uf_.size_of_root(k);
      if (size > r.largest_size) {
        r.largest = k;
        r.largest_size = size;
      }
      if (size >= min_piece) r.others.push_back(k);
    }
  });
  for (const Roots& r : roots)
    if (r.largest_size > largest_size_) {
      largest_ = r.largest;
      largest_size_ = r.largest_size;
    }
  for (const Roots& r : roots)
    for (const std::uint32_t root : r.others)
      if (root != largest_) {
        part_of_[root] = static_cast<std::int32_t>(part_roots_.size());
        part_roots_.push_back(root);
      }
}

// Only parts that may count are summed: the largest is kept anyway, and one smaller than
// min_piece never is (the largest part is most of the inliers: summing it was half the
// stage's time). Each block also counts its kept cells, for kept_points.
void InlierParts::sum_parts(double tol) {
  std::vector<SumsById<PlaneAccumulator>> met(blocks_.count());
  std::vector<std::size_t> largest_in(blocks_.count(), 0);
  for_each_block(blocks_, [&](std::size_t b, std::size_t begin, std::size_t end) {
    std::size_t in_largest = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t root = root_[i];
      if (root == largest_)
        ++in_largest;
      else if (part_of_[root] >= 0)
        met[b].at(part_of_[root]).add(c_.point(inliers_[i]));
    }
    largest_in[b] = in_largest;
  });
  std::vector<PlaneAccumulator> parts(part_roots_.size());
  for (const auto& block : met)
    for (const auto& [part, acc] : block.sums()) parts[static_cast<std::size_t>(part)].merge(acc);
  part_kept_.resize(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i)
    part_kept_[i] = parts[i].in_plane_sigma_m()[1] >= tol;
  kept_in_ = largest_in;
  for (std::size_t b = 0; b < blocks_.count(); ++b)
    for (const auto& [part, acc] : met[b].sums())
      if (part_kept_[static_cast<std::size_t>(part)]) kept_in_[b] += acc.count();
}

}  // namespace helix::process::detail
