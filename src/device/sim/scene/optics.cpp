#include "device/sim/scene/optics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace helix::sim {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

namespace optics_detail {

// The ziggurat of Marsaglia & Tsang (2000, "The ziggurat method for generating random
// variables"), 128 layers: a standard normal from one 64-bit draw in ≈ 99 % of calls (a table
// lookup, a compare and a multiply), instead of the polar method's logarithm, square root and
// division per pair. The tables are built once from std::exp/log.
struct Ziggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;       // start of the tail
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer
  static constexpr double kM = 2147483648.0;         // 2^31: the signed 32-bit draw's scale
  std::array<std::uint32_t, kLayers> k{};
  std::array<double, kLayers> w{}, f{};
  Ziggurat() {
    double dn = kR, tn = kR;
    const double q = kV / std::exp(-0.5 * dn * dn);
    k[0] = static_cast<std::uint32_t>((dn / q) * kM);
    k[1] = 0;
    w[0] = q / kM;
    w[kLayers - 1] = dn / kM;
    f[0] = 1.0;
    f[kLayers - 1] = std::exp(-0.5 * dn * dn);
    for (int i = kLayers - 2; i >= 1; --i) {
      const auto u = static_cast<std::size_t>(i);
      dn = std::sqrt(-2.0 * std::log(kV / dn + std::exp(-0.5 * dn * dn)));
      k[u + 1] = static_cast<std::uint32_t>((dn / tn) * kM);
      tn = dn;
      f[u] = std::exp(-0.5 * dn * dn);
      w[u] = dn / kM;
    }
  }
  static const Ziggurat& get() {
    static const Ziggurat z;
    return z;
  }
};

// SplitMix64 seeded from one draw of the engine's generator: the engine advances by exactly one
// value per beam whatever the beam hits, and the numbers are the same on every platform (unlike
// std::normal_distribution).
class LocalStream {
 public:
  LocalStream(std::uint64_t seed, const Ziggurat& z) : state_(seed), z_(&z) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in (0, 1).
  double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  /// A standard normal (the ziggurat; the layer from the low 7 bits, the signed abscissa from
  /// the high 32, so the two never share bits).
  double gaussian() {
    const Ziggurat& t = *z_;
    for (;;) {
      const std::uint64_t u = next();
      const auto i = static_cast<std::size_t>(u & (Ziggurat::kLayers - 1));
      const auto h = static_cast<std::int32_t>(static_cast<std::uint32_t>(u >> 32));
      const double x = static_cast<double>(h) * t.w[i];
      const std::uint32_t mag =
          h < 0 ? 0u - static_cast<std::uint32_t>(h) : static_cast<std::uint32_t>(h);
      if (mag < t.k[i]) return x;  // inside the layer's rectangle
      if (i == 0) {                // the tail beyond kR (Marsaglia's method)
        double tx, ty;
        do {
          tx = -std::log(uniform()) / Ziggurat::kR;
          ty = -std::log(uniform());
        } while (ty + ty < tx * tx);
        return h > 0 ? Ziggurat::kR + tx : -Ziggurat::kR - tx;
      }
      // The wedge between the rectangle and the curve.
      if (t.f[i] + uniform() * (t.f[i - 1] - t.f[i]) < std::exp(-0.5 * x * x)) return x;
    }
  }

 private:
  std::uint64_t state_;
  const Ziggurat* z_;
};

// What the footprint's sub-rays bring back, summed chunk by chunk.
struct Footprint {
  double power = 0;     // received power (P of OpticsOptions)
  double weighted = 0;  // Σ power · range
  double lo = std::numeric_limits<double>::infinity(),
         hi = -std::numeric_limits<double>::infinity();
  std::int32_t first_surface = -1;
  bool several_surfaces = false;

  void add_direct(double p, double range_m, std::int32_t surface) {
    add(p, range_m);
    lo = std::min(lo, range_m);
    hi = std::max(hi, range_m);
    if (first_surface < 0)
      first_surface = surface;
    else
      several_surfaces = several_surfaces || surface != first_surface;
  }
  void add(double p, double range_m) {
    power += p;
    weighted += p * range_m;
  }
};

}  // namespace optics_detail

using optics_detail::Footprint;
using optics_detail::LocalStream;

Optics::Optics(Scene scene, const RigProfile& rig, OpticsOptions options)
    : raycaster_(std::move(scene)),
      options_(options),
      max_range_m_(rig.sensor_max_range_m),
      set_point_c_(rig.temperature_set_point_c),
      zig_(&optics_detail::Ziggurat::get()) {
  OpticsOptions::params().validate(options_, ErrorKind::usage);
  cos_max_incidence_ = std::cos(options_.max_incidence_deg * kPi / 180.0);
  near_field2_ = options_.near_field_m * options_.near_field_m;
  for (const Surface& surf : raycaster_.scene().surfaces) {
    const Material& m = surf.material;
    const double sigma = m.lobe_deg * kPi / 180.0;
    shades_.push_back({m.reflectivity, m.specular, sigma, 2 * sigma * sigma});
  }
  // Equal-power strata of a Gaussian beam (I ∝ exp(−2ρ²/w²), power inside ρ: 1 − exp(−2ρ²/w²)):
  // the central ray stands for the innermost stratum, sub-ray k for stratum k at its median
  // radius, turned by the golden angle so the pattern covers every side of the spot.
  const auto n = static_cast<std::size_t>(options_.footprint_rays);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  pattern_.push_back({0.0, 0.0, 1.0 / static_cast<double>(n)});
  for (std::size_t k = 1; k < n; ++k) {
    const double f = (static_cast<double>(k) + 0.5) / static_cast<double>(n);
    const double rho = std::sqrt(-std::log(1.0 - f) / 2.0);
    const double a = golden * static_cast<double>(k);
    pattern_.push_back({rho * std::cos(a), rho * std::sin(a), 1.0 / static_cast<double>(n)});
  }
  // Sub-ray k leaves at exit_radius·(x u + y v) along d + half_div·(x u + y v); u, v and d are
  // orthonormal, so that direction's length is sqrt(1 + half_div²ρ²) whatever the beam: its
  // unit vector is a·d + b·u + c·v with constants per sub-ray.
  const double exit_radius = options_.beam_exit_diameter_m / 2;
  const double half_div = options_.beam_divergence_mrad * 1e-3 / 2;
  for (SubRay& s : pattern_) {
    const double a = 1.0 / std::sqrt(1.0 + half_div * half_div * (s.x * s.x + s.y * s.y));
    s.ox = exit_radius * s.x;
    s.oy = exit_radius * s.y;
    s.dd = a;
    s.dx = a * half_div * s.x;
    s.dy = a * half_div * s.y;
  }
}

double Optics::amplitude_for_power(double power) const {
  if (!(power > 0)) return -1e9;
  return options_.amplitude_ref + options_.amplitude_per_decade * std::log10(power);
}

double Optics::noise_sigma_m(double amplitude) const {
  constexpr double kLn10 = 2.302585092994046;
  const double weak = options_.noise_weak_m *
                      std::exp(-kLn10 * std::max(amplitude, 0.0) / options_.noise_decade_counts);
  return std::sqrt(options_.noise_floor_m * options_.noise_floor_m + weak * weak);
}

double Optics::effective_reflectivity(const Material& m, double cos_incidence) {
  double rho = m.reflectivity * cos_incidence;  // Lambert: the sensor looks along the beam
  if (m.specular > 0) {
    // A Gaussian lobe of width σ about the mirror direction, which is 2θ away from the way back
    // to the coaxial receiver; normalised so the lobe carries `specular` of the light. Relative to
    // Lambert's ρ/π this is specular · exp(−(2θ)²/2σ²) / (2σ²).
    const double theta = std::acos(std::clamp(cos_incidence, -1.0, 1.0));
    const double sigma = m.lobe_deg * kPi / 180.0;
    rho += m.specular * std::exp(-(4 * theta * theta) / (2 * sigma * sigma)) / (2 * sigma * sigma);
  }
  return rho;
}

// One beam's state between tracing its footprint and finishing its return.
struct Optics::BeamWork {
  LocalStream stream{0, optics_detail::Ziggurat::get()};
  double range_noise = 0, amplitude_noise = 0, ambient_noise = 0;  // standard normals
  BeamReturn out;
  Footprint fp;
};

BeamReturn Optics::measure_beam(const Beam& beam) const {
  BeamReturn out;
  measure_beams(std::span<const Beam>(&beam, 1), std::span<BeamReturn>(&out, 1));
  return out;
}

void Optics::measure_beams(std::span<const Beam> beams, std::span<BeamReturn> out) const {
  const std::size_t n = pattern_.size();
  // Whole footprints of consecutive beams share a packet (two of 8 sub-rays in 16 lanes); a
  // footprint larger than a packet takes several. Each ray's hit is independent of its lanes'
  // companions, so the grouping changes the speed and never the result.
  const std::size_t group = std::max<std::size_t>(1, raycaster_.packet_size() / n);
  std::array<Ray, kMaxRays> rays, bounce;
  std::array<RayHit, kMaxRays> hits, hits2;
  std::array<std::uint16_t, kMaxRays> bounce_of{};
  std::array<BeamWork, Raycaster::kMaxPacketSize> work;
  for (std::size_t first = 0; first < beams.size(); first += group) {
    const std::size_t m = std::min(group, beams.size() - first);
    for (std::size_t b = 0; b < m; ++b) start_beam(beams[first + b], work[b], &rays[b * n]);
    raycaster_.cast(std::span<const Ray>(rays.data(), m * n),
                    std::span<RayHit>(hits.data(), m * n));
    // Direct returns: each sub-ray's received power first (independent divisions that overlap),
    // then the footprints' sums in sub-ray order.
    std::array<double, kMaxRays> power;
    for (std::size_t r = 0; r < m * n; ++r) power[r] = direct_power(rays[r], hits[r]);
    std::size_t bounces = 0;
    for (std::size_t r = 0; r < m * n; ++r) {
      if (!(power[r] >= 0)) continue;
      const RayHit& h = hits[r];
      work[r / n].fp.add_direct(pattern_[r % n].weight * power[r], h.range_m, h.surface_id);
      if (options_.multipath && shades_[static_cast<std::size_t>(h.surface_id)].specular > 0) {
        mirror_ray(rays[r], h, work[r / n], bounce[bounces]);
        bounce_of[bounces++] = static_cast<std::uint16_t>(r);
      }
    }
    if (bounces > 0) {
      raycaster_.cast(std::span<const Ray>(bounce.data(), bounces),
                      std::span<RayHit>(hits2.data(), bounces), 1e-4);
      for (std::size_t i = 0; i < bounces; ++i) {
        const std::size_t r = bounce_of[i];
        shade_bounce(hits[r], bounce[i], hits2[i], pattern_[r % n].weight, work[r / n]);
      }
    }
    for (std::size_t b = 0; b < m; ++b) {
      work[b].out.surface_id = hits[b * n].surface_id;  // sub-ray 0 is the central ray: the truth
      work[b].out.true_range_m = hits[b * n].hit() ? hits[b * n].range_m : 0.0;
      out[first + b] = finish_beam(work[b], beams[first + b].temperature_c);
    }
  }
}

void Optics::start_beam(const Beam& beam, BeamWork& w, Ray* rays) const {
  w.stream = LocalStream(beam.noise_key, *zig_);
  w.range_noise = w.stream.gaussian();
  w.amplitude_noise = w.stream.gaussian();
  w.ambient_noise = w.stream.gaussian();
  w.out = BeamReturn{};
  w.fp = Footprint{};
  // Beam cross-section basis.
  const Eigen::Vector3d d = beam.direction.normalized();
  const Eigen::Vector3d ref =
      std::abs(d.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u = d.cross(ref).normalized(), v = d.cross(u);
  for (std::size_t k = 0; k < pattern_.size(); ++k) {
    const SubRay& s = pattern_[k];
    rays[k].origin_m = beam.origin_m + s.ox * u + s.oy * v;
    rays[k].direction = s.dd * d + s.dx * u + s.dy * v;
  }
}

double Optics::direct_power(const Ray& ray, const RayHit& h) const {
  if (!h.hit() || h.range_m > max_range_m_) return -1.0;
  const double cos_i = -h.normal.dot(ray.direction);
  if (cos_i < cos_max_incidence_) return -1.0;
  const Shade& m = shades_[static_cast<std::size_t>(h.surface_id)];
  return reflectivity(m, cos_i) / (h.range_m * h.range_m + near_field2_);
}

double Optics::reflectivity(const Shade& m, double cos_incidence) {
  // effective_reflectivity() with the lobe's constants precomputed (same arithmetic).
  double rho = m.reflectivity * cos_incidence;
  if (m.specular > 0) {
    const double theta = std::acos(std::clamp(cos_incidence, -1.0, 1.0));
    rho += m.specular * std::exp(-(4 * theta * theta) / m.two_sigma2) / m.two_sigma2;
  }
  return rho;
}

void Optics::mirror_ray(const Ray& ray, const RayHit& h, BeamWork& w, Ray& bounce) const {
  // The mirrored part lights another surface whose diffuse return comes back the same way:
  // it reports half the round trip, the range of the mirror image. The lobe scatters the
  // mirrored ray by σ = lobe_deg, so the ghost points behind a glossy door form a noisy
  // cloud (the corridor doors of 4.x) rather than a plane.
  const Eigen::Vector3d p = ray.origin_m + h.range_m * ray.direction;
  const Eigen::Vector3d mirror = ray.direction - 2 * ray.direction.dot(h.normal) * h.normal;
  const Eigen::Vector3d ref2 =
      std::abs(mirror.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d t1 = mirror.cross(ref2).normalized(), t2 = mirror.cross(t1);
  const double g0 = w.stream.gaussian(), g1 = w.stream.gaussian();
  const double sigma = shades_[static_cast<std::size_t>(h.surface_id)].sigma_rad;
  bounce = {p, (mirror + sigma * (g0 * t1 + g1 * t2)).normalized()};
}

void Optics::shade_bounce(const RayHit& h1, const Ray& bounce, const RayHit& h2, double weight,
                          BeamWork& w) const {
  const double path = h1.range_m + h2.range_m;
  if (!h2.hit() || path > max_range_m_) return;
  const double cos2 = -h2.normal.dot(bounce.direction);
  if (cos2 < cos_max_incidence_) return;
  const Shade& m1 = shades_[static_cast<std::size_t>(h1.surface_id)];
  const Shade& m2 = shades_[static_cast<std::size_t>(h2.surface_id)];
  w.fp.add(weight * m1.specular * reflectivity(m2, cos2) / (path * path + near_field2_), path);
}

BeamReturn Optics::finish_beam(BeamWork& w, double temperature_c) const {
  const OpticsOptions& o = options_;
  const Footprint& fp = w.fp;
  BeamReturn& out = w.out;
  // Power-weighted range over the footprint (Fig. 3.29's mixed pixels); mixed when the
  // returning sub-rays lie on different surfaces at ranges further apart than the threshold.
  out.mixed = fp.several_surfaces && fp.hi - fp.lo > o.mixed_threshold_m;

  const double amp = amplitude_for_power(fp.power);
  const auto& surfaces = raycaster_.scene().surfaces;
  const double ambient_rho =
      out.surface_id >= 0 ? surfaces[static_cast<std::size_t>(out.surface_id)].material.reflectivity
                          : 0;
  const double ambient = o.ambient_level * ambient_rho + (o.range_noise ? w.ambient_noise : 0.0);
  out.ambient = static_cast<std::uint8_t>(std::clamp(std::lround(ambient), 0L, 255L));
  if (!(amp > 0)) {  // below the detector's floor: no range at all
    out.weak = true;
    return out;
  }
  // Residual of the amplitude-dependent range walk (A.4: up to 3 in before calibration; the
  // calibration is exact at mid-scale, weaker returns read long, stronger ones short), and the
  // drift of a sensor still warming towards its set point (2.4.2).
  const double walk =
      o.calibration_residual * o.range_walk_m * (0.5 - std::clamp(amp / 255.0, 0.0, 1.0));
  const double drift = o.warmup_drift_m_per_c * std::max(0.0, set_point_c_ - temperature_c);
  double range = fp.weighted / fp.power + walk + drift;
  if (o.range_noise) range += noise_sigma_m(amp) * w.range_noise;
  const double amp_read = amp + (o.range_noise ? o.amplitude_noise * w.amplitude_noise : 0.0);
  out.amplitude = static_cast<std::uint8_t>(std::clamp(std::lround(amp_read), 0L, 255L));
  out.weak = amp < o.weak_amplitude;
  out.range_m = std::max(range, 0.0);
  return out;
}

}  // namespace helix::sim
