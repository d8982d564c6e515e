#include "device/sim/scene/raycaster.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "device/sim/scene/intersect.hpp"

namespace helix::sim {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// What an Embree user geometry calls back into: one analytic surface.
struct UserPrim {
  const SurfaceGeometry* geometry = nullptr;
};

void user_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* prim = static_cast<const UserPrim*>(args->geometryUserPtr);
  Eigen::Vector3d lo, hi;
  surface_bounds(*prim->geometry, lo, hi);
  // Pad by a relative float epsilon so the float box never clips the exact surface.
  const double pad = 1e-5 * (1.0 + hi.cwiseAbs().maxCoeff() + lo.cwiseAbs().maxCoeff());
  RTCBounds* b = args->bounds_o;
  b->lower_x = static_cast<float>(lo.x() - pad);
  b->lower_y = static_cast<float>(lo.y() - pad);
  b->lower_z = static_cast<float>(lo.z() - pad);
  b->upper_x = static_cast<float>(hi.x() + pad);
  b->upper_y = static_cast<float>(hi.y() + pad);
  b->upper_z = static_cast<float>(hi.z() + pad);
}

// Shared by the intersect and occluded callbacks: the ray i of an Embree N-packet against the
// analytic surface, in double precision. Returns the hit in Embree's ray parameter.
bool user_hit(const UserPrim& prim, RTCRayN* rays, unsigned n, unsigned i, float& t_out,
              Eigen::Vector3d& normal) {
  const Eigen::Vector3d o(RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i),
                          RTCRayN_org_z(rays, n, i));
  const Eigen::Vector3d d(RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i),
                          RTCRayN_dir_z(rays, n, i));
  const double len = d.norm();
  if (!(len > 0)) return false;
  SurfaceHit h;
  const double t_min = static_cast<double>(RTCRayN_tnear(rays, n, i)) * len;
  const double t_max = static_cast<double>(RTCRayN_tfar(rays, n, i)) * len;
  if (!intersect_surface(*prim.geometry, 0, o, d / len, t_min, t_max, h)) return false;
  t_out = static_cast<float>(h.t_m / len);
  normal = h.normal;
  return true;
}

void user_intersect(const RTCIntersectFunctionNArguments* args) {
  const auto* prim = static_cast<const UserPrim*>(args->geometryUserPtr);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    float t = 0;
    Eigen::Vector3d n;
    if (!user_hit(*prim, rays, args->N, i, t, n)) continue;
    RTCRayN_tfar(rays, args->N, i) = t;
    RTCHitN_Ng_x(hits, args->N, i) = static_cast<float>(n.x());
    RTCHitN_Ng_y(hits, args->N, i) = static_cast<float>(n.y());
    RTCHitN_Ng_z(hits, args->N, i) = static_cast<float>(n.z());
    RTCHitN_u(hits, args->N, i) = 0.0f;
    RTCHitN_v(hits, args->N, i) = 0.0f;
    RTCHitN_primID(hits, args->N, i) = args->primID;
    RTCHitN_geomID(hits, args->N, i) = args->geomID;
    RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
  }
}

void user_occluded(const RTCOccludedFunctionNArguments* args) {
  const auto* prim = static_cast<const UserPrim*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    float t = 0;
    Eigen::Vector3d n;
    if (user_hit(*prim, args->ray, args->N, i, t, n))
      RTCRayN_tfar(args->ray, args->N, i) = -kInfinity;
  }
}

std::string device_error_text(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

}  // namespace

struct Raycaster::Impl {
  Scene scene;
  RTCDevice device = nullptr;
  RTCScene rtc_scene = nullptr;
  // Embree geomID → surface, and how its hits are refined.
  struct Geom {
    std::int32_t surface_id = -1;
    bool flat = false;      // a rectangle or disc: its plane is `normal`·(p − `point`) = 0
    bool analytic = false;  // sphere or cylinder side: intersect_surface
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(), point = Eigen::Vector3d::Zero();
  };
  std::vector<Geom> geoms;
  std::vector<UserPrim> user_prims;  // stable: reserved before any pointer is taken
  std::size_t triangles = 0;

  ~Impl() {
    if (rtc_scene) rtcReleaseScene(rtc_scene);
    if (device) rtcReleaseDevice(device);
  }

  void check(const char* what) const {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE)
      throw Error::device("embree", std::string(what) + ": " + device_error_text(e));
  }

  void attach(RTCGeometry g, std::int32_t surface_id) {
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(rtc_scene, g);
    rtcReleaseGeometry(g);
    if (geoms.size() <= id) geoms.resize(id + 1);
    Geom& info = geoms[id];
    info.surface_id = surface_id;
    const SurfaceGeometry& sg = scene.surfaces[static_cast<std::size_t>(surface_id)].geometry;
    if (const auto* p = std::get_if<PlaneRect>(&sg)) {
      info = {surface_id, true, false, p->normal, p->center_m};
    } else if (const auto* d = std::get_if<Disc>(&sg)) {
      info = {surface_id, true, false, d->normal, d->center_m};
    } else {
      info.analytic =
          std::holds_alternative<Sphere>(sg) || std::holds_alternative<CylinderSide>(sg);
    }
  }

  void add_triangles(const std::vector<Eigen::Vector3d>& v,
                     const std::vector<std::array<std::uint32_t, 3>>& tris, std::int32_t id) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), v.size()));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tris.size()));
    check("allocating a triangle buffer");
    for (std::size_t k = 0; k < v.size(); ++k)
      for (int c = 0; c < 3; ++c)
        vb[3 * k + static_cast<std::size_t>(c)] = static_cast<float>(v[k][c]);
    for (std::size_t k = 0; k < tris.size(); ++k)
      for (std::size_t c = 0; c < 3; ++c) ib[3 * k + c] = tris[k][c];
    triangles += tris.size();
    attach(g, id);
  }

  void add_user(const Surface& s) {
    user_prims.push_back(UserPrim{&s.geometry});
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, 1);
    rtcSetGeometryUserData(g, &user_prims.back());
    rtcSetGeometryBoundsFunction(g, user_bounds, nullptr);
    rtcSetGeometryIntersectFunction(g, user_intersect);
    rtcSetGeometryOccludedFunction(g, user_occluded);
    attach(g, s.id);
  }

  // Double-precision range and normal of a hit Embree found on (surface, prim).
  RayHit refine(const Ray& ray, unsigned geom, unsigned prim, float t, const Eigen::Vector3d& ng,
                double t_min) const {
    RayHit out;
    if (geom >= geoms.size() || geoms[geom].surface_id < 0) return out;
    const Geom& g = geoms[geom];
    out.surface_id = g.surface_id;
    SurfaceHit h;
    bool exact = false;
    if (g.flat) {  // the supporting plane, as intersect_supporting_plane (inlined: hot path)
      const double den = g.normal.dot(ray.direction);
      exact = std::abs(den) >= 1e-300;
      if (exact) {
        h.t_m = g.normal.dot(g.point - ray.origin_m) / den;
        h.normal = g.normal;
      }
    } else {
      const SurfaceGeometry& sg = scene.surfaces[static_cast<std::size_t>(out.surface_id)].geometry;
      exact = g.analytic ? intersect_surface(sg, prim, ray.origin_m, ray.direction, t_min,
                                             std::numeric_limits<double>::infinity(), h)
                         : intersect_supporting_plane(sg, prim, ray.origin_m, ray.direction, h);
    }
    // Float and double rays can disagree right at a silhouette; keep Embree's answer there.
    if (!exact ||
        !(std::abs(h.t_m - static_cast<double>(t)) < 1e-3 * (1.0 + static_cast<double>(t)))) {
      h.t_m = static_cast<double>(t);
      h.normal = ng.normalized();
    }
    out.range_m = h.t_m;
    out.normal = h.normal.dot(ray.direction) > 0 ? -h.normal : h.normal;
    return out;
  }
};

Raycaster::Raycaster(Scene scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.scene = std::move(scene);
  m.device = rtcNewDevice("verbose=0");
  if (!m.device) throw Error::device("embree", "cannot create an Embree device");
  m.rtc_scene = rtcNewScene(m.device);
  // Robust: watertight edges, so no beam slips between the two triangles of a wall.
  rtcSetSceneFlags(m.rtc_scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(m.rtc_scene, RTC_BUILD_QUALITY_HIGH);
  m.user_prims.reserve(m.scene.surfaces.size());
  for (const Surface& s : m.scene.surfaces) {
    if (const auto* p = std::get_if<PlaneRect>(&s.geometry)) {
      const Eigen::Vector3d u = p->up * (p->height_m / 2), r = p->right() * (p->width_m / 2);
      const std::vector<Eigen::Vector3d> v = {p->center_m - u - r, p->center_m - u + r,
                                              p->center_m + u + r, p->center_m + u - r};
      m.add_triangles(v, {{0, 1, 2}, {0, 2, 3}}, s.id);
    } else if (const auto* mesh = std::get_if<TriangleMesh>(&s.geometry)) {
      m.add_triangles(mesh->vertices_m, mesh->triangles, s.id);
    } else {
      m.add_user(s);
    }
  }
  rtcCommitScene(m.rtc_scene);
  m.check("building the scene");
  // Two beams' footprints per packet where the CPU traces 16 rays at once (AVX-512), one
  // otherwise (rtcIntersect16 would be split into smaller packets there).
  packet_size_ =
      rtcGetDeviceProperty(m.device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) ? 16 : 8;
}

Raycaster::~Raycaster() = default;

const Scene& Raycaster::scene() const {
  return impl_->scene;
}
std::size_t Raycaster::triangle_count() const {
  return impl_->triangles;
}

RayHit Raycaster::cast(const Ray& ray, double t_min) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(ray.origin_m.x());
  rh.ray.org_y = static_cast<float>(ray.origin_m.y());
  rh.ray.org_z = static_cast<float>(ray.origin_m.z());
  rh.ray.dir_x = static_cast<float>(ray.direction.x());
  rh.ray.dir_y = static_cast<float>(ray.direction.y());
  rh.ray.dir_z = static_cast<float>(ray.direction.z());
  rh.ray.tnear = static_cast<float>(t_min);
  rh.ray.tfar = kInfinity;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->rtc_scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return impl_->refine(ray, rh.hit.geomID, rh.hit.primID, rh.ray.tfar,
                       Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z), t_min);
}

namespace {

template <std::size_t K>
struct Packet;
template <>
struct Packet<8> {
  using RayHit = RTCRayHit8;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit8* r) {
    rtcIntersect8(valid, s, c, r);
  }
};
template <>
struct Packet<16> {
  using RayHit = RTCRayHit16;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit16* r) {
    rtcIntersect16(valid, s, c, r);
  }
};

}  // namespace

template <std::size_t K>
void Raycaster::cast_packets(std::span<const Ray> rays, std::span<RayHit> hits,
                             double t_min) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // a beam's sub-rays are nearly parallel
  for (std::size_t start = 0; start < rays.size(); start += K) {
    const std::size_t n = std::min(K, rays.size() - start);
    alignas(64) typename Packet<K>::RayHit rh;
    alignas(64) int valid[K];
    for (std::size_t i = 0; i < K; ++i) {
      const Ray& r = rays[start + std::min(i, n - 1)];
      valid[i] = i < n ? -1 : 0;
      rh.ray.org_x[i] = static_cast<float>(r.origin_m.x());
      rh.ray.org_y[i] = static_cast<float>(r.origin_m.y());
      rh.ray.org_z[i] = static_cast<float>(r.origin_m.z());
      rh.ray.dir_x[i] = static_cast<float>(r.direction.x());
      rh.ray.dir_y[i] = static_cast<float>(r.direction.y());
      rh.ray.dir_z[i] = static_cast<float>(r.direction.z());
      rh.ray.tnear[i] = static_cast<float>(t_min);
      rh.ray.tfar[i] = kInfinity;
      rh.ray.time[i] = 0.0f;
      rh.ray.mask[i] = 0xFFFFFFFFu;
      rh.ray.id[i] = static_cast<unsigned>(i);
      rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    Packet<K>::intersect(valid, impl_->rtc_scene, &ctx, &rh);
    for (std::size_t i = 0; i < n; ++i) {
      hits[start + i] =
          rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID
              ? RayHit{}
              : impl_->refine(rays[start + i], rh.hit.geomID[i], rh.hit.primID[i], rh.ray.tfar[i],
                              Eigen::Vector3d(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]),
                              t_min);
    }
  }
}

void Raycaster::cast(std::span<const Ray> rays, std::span<RayHit> hits, double t_min) const {
  if (packet_size_ == 16)
    cast_packets<16>(rays, hits, t_min);
  else
    cast_packets<8>(rays, hits, t_min);
}

}  // namespace helix::sim
