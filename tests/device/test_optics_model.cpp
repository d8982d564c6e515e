// The AccuRange model: amplitude falls with range and incidence; range noise grows as amplitude
// falls; the thesis' sanity points; glossy surfaces; warm-up drift; determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/params_json.hpp"
#include "core/rig_profile.hpp"
#include "device/sim/scene/optics.hpp"
#include "scene_test_util.hpp"

namespace helix::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const RigProfile kRig = default_rig_profile();

// A 6 × 6 m plane whose centre lies `range_m` along +x, turned by `incidence_deg` about y.
std::string plane_scene(double range_m, double incidence_deg, const std::string& material) {
  const double a = incidence_deg * kDeg;
  return R"({"objects": [{"name": "p", "type": "plane", "center_m": [)" + std::to_string(range_m) +
         R"(, 0, 0], "normal": [)" + std::to_string(-std::cos(a)) + ", 0, " +
         std::to_string(std::sin(a)) + R"(], "up": [0, 1, 0], "size_m": [6, 6], "material": )" +
         material + "}]}";
}
const std::string kCardboard = R"({"reflectivity": 0.6})";
const std::string kGloss = R"({"reflectivity": 0.04, "specular": 0.08, "lobe_deg": 4})";

OpticsOptions ideal() {
  OpticsOptions o;
  o.range_noise = false;
  o.calibration_residual = 0.0;
  return o;
}

BeamReturn fire(const Optics& optics, std::uint64_t seed = 1,
                double temperature_c = kRig.temperature_set_point_c) {
  std::mt19937_64 rng(seed);
  return optics.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), temperature_c, rng);
}

struct Stats {
  double mean_m = 0, sd_m = 0, amplitude = 0;
};
Stats sample(const Optics& optics, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  double s = 0, s2 = 0, a = 0;
  for (int i = 0; i < n; ++i) {
    const BeamReturn r = optics.measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                                        kRig.temperature_set_point_c, rng);
    s += r.range_m;
    s2 += r.range_m * r.range_m;
    a += r.amplitude;
  }
  const double mean = s / n;
  return {mean, std::sqrt(std::max(0.0, s2 / n - mean * mean)), a / n};
}

TEST(OpticsModel, AmplitudeFallsWithRangeAndDropsOutAtMaxRange) {
  int last = 256;
  for (double r : {0.5, 1.0, 2.0, 4.0, 8.0, 12.0, 14.5}) {
    const BeamReturn b =
        fire(Optics(test::scene_from_text(plane_scene(r, 0, kCardboard)), kRig, ideal()));
    EXPECT_LT(b.amplitude, last) << r;
    EXPECT_NEAR(b.range_m, r, 1e-3);
    last = b.amplitude;
  }
  // Beyond the profile's 15 m nothing comes back, though the surface is there.
  const BeamReturn far =
      fire(Optics(test::scene_from_text(plane_scene(15.5, 0, kCardboard)), kRig, ideal()));
  EXPECT_EQ(far.range_m, 0.0);
  EXPECT_EQ(far.amplitude, 0);
  EXPECT_TRUE(far.weak);
  EXPECT_EQ(far.surface_id, 0);
  EXPECT_NEAR(far.true_range_m, 15.5, 1e-9);
}

TEST(OpticsModel, AmplitudeFallsWithIncidenceAsLambertSays) {
  int last = 256;
  for (double a : {0.0, 20.0, 40.0, 60.0, 80.0}) {
    const BeamReturn b =
        fire(Optics(test::scene_from_text(plane_scene(2, a, kCardboard)), kRig, ideal()));
    EXPECT_LT(b.amplitude, last) << a;
    last = b.amplitude;
  }
  const OpticsOptions o;
  const int at0 =
      fire(Optics(test::scene_from_text(plane_scene(2, 0, kCardboard)), kRig, ideal())).amplitude;
  const int at60 =
      fire(Optics(test::scene_from_text(plane_scene(2, 60, kCardboard)), kRig, ideal())).amplitude;
  EXPECT_NEAR(at0 - at60, -o.amplitude_per_decade * std::log10(0.5), 1.5);  // cos 60° = 1/2
  // Grazing, beyond max_incidence_deg: no return.
  const BeamReturn grazing =
      fire(Optics(test::scene_from_text(plane_scene(2, 89.5, kCardboard)), kRig, ideal()));
  EXPECT_EQ(grazing.range_m, 0.0);
  EXPECT_TRUE(grazing.weak);
}

TEST(OpticsModel, RangeNoiseGrowsAsAmplitudeFalls) {
  double last_sd = 0;
  int last_amp = 256;
  for (double r : {1.0, 4.0, 10.0}) {
    const Optics optics(test::scene_from_text(plane_scene(r, 0, kCardboard)), kRig);
    const Stats s = sample(optics, 4000, 42);
    EXPECT_GT(s.sd_m, last_sd) << r;
    EXPECT_LT(s.amplitude, last_amp) << r;
    // The measured spread is the model's σ at that amplitude.
    EXPECT_NEAR(s.sd_m, optics.noise_sigma_m(s.amplitude), 0.1 * optics.noise_sigma_m(s.amplitude))
        << r;
    EXPECT_NEAR(s.mean_m, r, 3e-3) << r;  // accuracy 2.5 mm plus the sampling error
    last_sd = s.sd_m;
    last_amp = static_cast<int>(s.amplitude);
  }
}

// The range noise is normal (the ziggurat generator): its spread about the noise-free range
// has the normal law's mean, central fractions and a tail beyond the ziggurat's base layer.
TEST(OpticsModel, RangeNoiseIsNormal) {
  const Scene scene = test::scene_from_text(plane_scene(4.0, 0, kCardboard));
  OpticsOptions quiet;
  quiet.range_noise = false;
  const double r0 = fire(Optics(scene, kRig, quiet)).range_m;
  const Optics optics(scene, kRig);
  // 25 000 draws under ASan + UBSan (HELIX_TEST_SANITIZED), 100 000 in Release; each tolerance
  // stays the same number of standard errors (times sqrt(100 000 / N)).
  const int kN = HELIX_TEST_SANITIZED ? 25000 : 100000;
  const double k = std::sqrt(100000.0 / kN);
  std::vector<double> e(static_cast<std::size_t>(kN));
  std::mt19937_64 rng(7);
  double s = 0, s2 = 0;
  for (double& x : e) {
    x = optics
            .measure(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                     kRig.temperature_set_point_c, rng)
            .range_m -
        r0;
    s += x;
    s2 += x * x;
  }
  const double sd = std::sqrt(s2 / kN);
  EXPECT_NEAR(s / kN / sd, 0.0, 0.015 * k);  // mean: 4.7 standard errors
  int in1 = 0, in2 = 0, out3 = 0, out35 = 0;
  for (const double x : e) {
    const double z = std::abs(x / sd);
    in1 += z < 1;
    in2 += z < 2;
    out3 += z > 3;
    out35 += z > 3.5;
  }
  EXPECT_NEAR(in1 / double(kN), 0.6827, 0.007 * k);
  EXPECT_NEAR(in2 / double(kN), 0.9545, 0.003 * k);
  EXPECT_NEAR(out3 / double(kN), 0.0027, 0.0008 * k);
  // P(|z| > 3.5) = 4.7e-4: ≈ 47 expected of 100 000 (20 < n < 90), ≈ 12 of 25 000 (5 < n < 22)
  EXPECT_GT(out35, 20 * kN / 100000);
  EXPECT_LT(out35, 90 * kN / 100000);
}

TEST(OpticsModel, CalibratedAgainstTheThesisNumbers) {
  const Optics optics(test::scene_from_text(plane_scene(1, 0, kCardboard)), kRig);
  // Tables 2.2, 2.3, 2.5: amplitudes 98–106 at 0.27–0.29 m (a light surface, ρ ≈ 0.45–0.8).
  for (const char* m : {R"({"reflectivity": 0.45})", R"({"reflectivity": 0.8})"}) {
    const int a =
        fire(Optics(test::scene_from_text(plane_scene(0.27, 0, m)), kRig, ideal())).amplitude;
    EXPECT_GE(a, 98) << m;
    EXPECT_LE(a, 110) << m;
  }
  // Table 2.4: σ ≈ 6.2 mm at amplitude 23–24; Table 2.1: ≈ 7.2 mm at 31–34 (one fit through
  // both, as they disagree in order); Tables 2.2/2.3: ≈ 1.3 mm at 98–103 (1 mm steps);
  // appendix A: repeatability 0.5 mm at strong returns.
  EXPECT_NEAR(optics.noise_sigma_m(24), 0.0062, 0.0013);
  EXPECT_NEAR(optics.noise_sigma_m(32), 0.0072, 0.0013);
  EXPECT_NEAR(optics.noise_sigma_m(100), 0.0012, 0.0004);
  EXPECT_LT(optics.noise_sigma_m(255), 0.0006);
  // The signal of an ordinary surface (ρ = 0.5) drops out at the 15 m maximum range.
  const BeamReturn edge = fire(Optics(
      test::scene_from_text(plane_scene(14.9, 0, R"({"reflectivity": 0.5})")), kRig, ideal()));
  EXPECT_NEAR(edge.amplitude, OpticsOptions{}.weak_amplitude, 2.0);
  // The uncalibrated weak-to-strong walk is 76 mm (A.4); what calibration leaves stays within
  // the 2.5 mm accuracy.
  const OpticsOptions o;
  EXPECT_LE(o.calibration_residual * o.range_walk_m / 2, kRig.range_accuracy_m);
}

TEST(OpticsModel, GlossyReturnsLittleAwayFromNormalIncidence) {
  const int gloss0 =
      fire(Optics(test::scene_from_text(plane_scene(2, 0, kGloss)), kRig, ideal())).amplitude;
  const int card0 =
      fire(Optics(test::scene_from_text(plane_scene(2, 0, kCardboard)), kRig, ideal())).amplitude;
  EXPECT_GT(gloss0, card0);  // the specular lobe straight back
  for (double a : {15.0, 30.0, 60.0}) {
    const int gloss =
        fire(Optics(test::scene_from_text(plane_scene(2, a, kGloss)), kRig, ideal())).amplitude;
    const int card =
        fire(Optics(test::scene_from_text(plane_scene(2, a, kCardboard)), kRig, ideal())).amplitude;
    EXPECT_LT(gloss, card - 25) << a;
    EXPECT_LT(gloss, gloss0 - 50) << a;
  }
}

TEST(OpticsModel, GlossyMultipathScattersRangesBehindTheSurface) {
  // A glossy panel turned 30° mirrors the beam onto a wall at z = 2 m.
  const Optics optics(test::scene_from_text(R"({"objects": [
      {"name": "door", "type": "plane", "center_m": [2, 0, 0], "normal": [-0.8660254, 0, 0.5], "up": [0, 1, 0],
       "size_m": [2, 2], "material": {"reflectivity": 0.04, "specular": 0.08, "lobe_deg": 4}},
      {"name": "wall", "type": "plane", "center_m": [0, 0, 2], "normal": [0, 0, -1], "up": [0, 1, 0],
       "size_m": [20, 20], "material": {"reflectivity": 0.75}}]})"),
                      kRig, ideal());
  const Stats s = sample(optics, 1000, 4);
  EXPECT_GT(s.mean_m, 2.1);  // the ghost lies behind the door
  EXPECT_GT(s.sd_m, 0.003);  // and is a cloud (the lobe scatters it), not a surface
  OpticsOptions no_mp = ideal();
  no_mp.multipath = false;
  const Stats direct = sample(Optics(optics.scene(), kRig, no_mp), 1000, 4);
  EXPECT_NEAR(direct.mean_m, 2.0, 1e-3);
  EXPECT_LT(direct.sd_m, 1e-6);
}

TEST(OpticsModel, WarmUpDriftBelowTheSetPoint) {
  const Optics optics(test::scene_from_text(plane_scene(2, 0, kCardboard)), kRig, ideal());
  const double warm = fire(optics, 1, kRig.temperature_set_point_c).range_m;
  const double cold = fire(optics, 1, 20.0).range_m;
  EXPECT_NEAR(cold - warm,
              OpticsOptions{}.warmup_drift_m_per_c * (kRig.temperature_set_point_c - 20.0), 1e-9);
  EXPECT_DOUBLE_EQ(fire(optics, 1, kRig.temperature_set_point_c + 2).range_m, warm);
}

TEST(OpticsModel, SameSeedSameResultsAndAFixedDrawCount) {
  const Optics optics(test::scene_from_text(plane_scene(3, 10, kGloss)), kRig);
  std::mt19937_64 a(99), b(99), c(100), skip(99);
  bool differs = false;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d d(1, 0.001 * i, 0);
    const BeamReturn ra = optics.measure(Eigen::Vector3d::Zero(), d.normalized(), 30, a);
    const BeamReturn rb = optics.measure(Eigen::Vector3d::Zero(), d.normalized(), 30, b);
    const BeamReturn rc = optics.measure(Eigen::Vector3d::Zero(), d.normalized(), 30, c);
    ASSERT_EQ(ra.range_m, rb.range_m);
    ASSERT_EQ(ra.amplitude, rb.amplitude);
    ASSERT_EQ(ra.ambient, rb.ambient);
    differs = differs || ra.range_m != rc.range_m;
  }
  EXPECT_TRUE(differs);
  skip.discard(200);  // one draw per beam, whatever it hits
  EXPECT_EQ(a, skip);
}

TEST(OpticsModel, AmbientFollowsTheSurfaceAndWeakFlagsFaintReturns) {
  const auto white = fire(
      Optics(test::scene_from_text(plane_scene(2, 0, R"({"reflectivity": 1})")), kRig, ideal()));
  const auto dark = fire(
      Optics(test::scene_from_text(plane_scene(2, 0, R"({"reflectivity": 0.1})")), kRig, ideal()));
  EXPECT_EQ(white.ambient, static_cast<int>(OpticsOptions{}.ambient_level));
  EXPECT_LT(dark.ambient, white.ambient / 5);
  EXPECT_FALSE(white.weak);
  const auto faint = fire(Optics(
      test::scene_from_text(plane_scene(12, 40, R"({"reflectivity": 0.3})")), kRig, ideal()));
  EXPECT_TRUE(faint.weak);
  EXPECT_GT(faint.range_m, 0.0);  // weak, but still a (noisy) range
}

TEST(OpticsModel, OptionsAreValidatedThroughTheirTable) {
  OpticsOptions o;
  o.footprint_rays = 0;
  const Scene s = test::scene_from_text(plane_scene(2, 0, kCardboard));
  try {
    Optics bad(s, kRig, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    EXPECT_NE(std::string(e.what()).find("footprint_rays"), std::string::npos);
  }
  // Every option is declared once, with a unit-carrying key where it has a unit.
  for (const auto& e : OpticsOptions::params().entries()) {
    EXPECT_FALSE(e.spec.flag.empty()) << e.spec.key;
    EXPECT_FALSE(e.spec.help.empty()) << e.spec.key;
  }
  EXPECT_EQ(OpticsOptions::params().to_json(OpticsOptions{})["noise_floor_m"], 0.0005);
}

}  // namespace
}  // namespace helix::sim
