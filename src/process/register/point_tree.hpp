#pragma once
/// A kd-tree over a point set (nanoflann) answering nearest-neighbour queries: the
/// correspondences of ICP and the overlap figures.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

namespace helix::process {

class PointTree {
 public:
  /// Keeps a reference to `points`: they must outlive the tree and stay unchanged.
  explicit PointTree(const std::vector<Eigen::Vector3d>& points);
  ~PointTree();
  PointTree(const PointTree&) = delete;
  PointTree& operator=(const PointTree&) = delete;

  /// The nearest point to `q` and its squared distance; false for an empty tree. Safe to call
  /// from many threads at once.
  bool nearest(const Eigen::Vector3d& q, std::uint32_t& index, double& distance2_m2) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace helix::process
