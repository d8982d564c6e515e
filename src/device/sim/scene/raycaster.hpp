#pragma once
/// Ray casting through Embree 3: flat surfaces and meshes as Embree triangles, spheres,
/// cylinders and discs as Embree user geometry with exact intersect callbacks; every hit is
/// refined in double precision against its surface's closed form. Thread-safe once built.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>

#include "device/sim/scene/scene.hpp"

namespace helix::sim {

struct Ray {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit
};

struct RayHit {
  std::int32_t surface_id = -1;  ///< -1 = nothing hit
  double range_m = 0.0;          ///< exact distance from the origin along the direction
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, facing the ray (n·d ≤ 0)
  bool hit() const { return surface_id >= 0; }
};

class Raycaster {
 public:
  /// Builds the Embree BVH over the scene's surfaces. Throws Error::device when Embree fails.
  explicit Raycaster(Scene scene);
  ~Raycaster();
  Raycaster(const Raycaster&) = delete;
  Raycaster& operator=(const Raycaster&) = delete;

  /// Nearest hit beyond `t_min` metres.
  RayHit cast(const Ray& ray, double t_min = 0.0) const;
  /// Casts `rays` (any count) in Embree packets of packet_size(); `hits` must be as long as
  /// `rays`. A ray's hit does not depend on the other rays of its packet.
  void cast(std::span<const Ray> rays, std::span<RayHit> hits, double t_min = 0.0) const;
  /// Rays Embree traces together: 16 where the CPU has AVX-512, else 8.
  std::size_t packet_size() const { return packet_size_; }
  /// The largest packet_size() on any CPU.
  static constexpr std::size_t kMaxPacketSize = 16;

  const Scene& scene() const;
  /// Triangles handed to Embree (flat surfaces count two each).
  std::size_t triangle_count() const;

 private:
  template <std::size_t K>
  void cast_packets(std::span<const Ray> rays, std::span<RayHit> hits, double t_min) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t packet_size_ = 8;
};

}  // namespace helix::sim
