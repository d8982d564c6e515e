#include "process/register/point_tree.hpp"

#include <nanoflann.hpp>

namespace helix::process {

namespace {

// nanoflann's dataset interface over the caller's points.
struct Dataset {
  const std::vector<Eigen::Vector3d>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<Eigen::Index>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;  // nanoflann computes it
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Dataset>,
                                                 Dataset, 3, std::uint32_t>;

}  // namespace

struct PointTree::Impl {
  explicit Impl(const std::vector<Eigen::Vector3d>& p)
      : data{p}, tree(3, data, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}
  Dataset data;
  Tree tree;
};

PointTree::PointTree(const std::vector<Eigen::Vector3d>& points)
    : impl_(std::make_unique<Impl>(points)) {}

PointTree::~PointTree() = default;

bool PointTree::nearest(const Eigen::Vector3d& q, std::uint32_t& index,
                        double& distance2_m2) const {
  if (impl_->data.points.empty()) return false;
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&index, &distance2_m2);
  impl_->tree.findNeighbors(result, q.data(), nanoflann::SearchParams());
  return result.size() == 1;
}

}  // namespace helix::process
