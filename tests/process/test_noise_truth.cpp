/// Precision and recall of the noisy-point methods against the virtual rig's ground truth on the
/// chapter-4 scenes with depth edges (issue 4: `mixed` ≥ 0.9 for both).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "noise_truth.hpp"
#include "process/noise/noise.hpp"
#include "process/preprocess/resolution.hpp"

namespace helix::process {
namespace {

struct Scores {
  test::PrecisionRecall thesis, mixed;
};

Scores score_scene(const std::string& scene, std::int64_t seed = 1) {
  test::TruthScan scan = test::simulate_truth_scan(scene, test::chapter4_params(), seed);
  Grid& g = scan.pre.grid;
  const auto res = tour_resolutions(g);
  Scores s;
  NoiseOptions o;
  o.method = "thesis";
  mark_noise(g, res, o);
  s.thesis = test::score_noise(g, scan.truth);
  o.method = "mixed";
  mark_noise(g, res, o);
  s.mixed = test::score_noise(g, scan.truth);
  return s;
}

TEST(NoiseTruth, MixedFindsTheMixedPixelsOfEveryChapter4Scene) {
  test::PrecisionRecall thesis_all, mixed_all;
  const std::vector<std::string> scenes = test::noise_truth_scenes();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    // Every other scene under ASan + UBSan (HELIX_TEST_SANITIZED); all nine in Release.
    if (HELIX_TEST_SANITIZED && i % 2 == 1) continue;
    const std::string& scene = scenes[i];
    const Scores s = score_scene(scene);
    std::printf(
        "%-22s mixed %4llu | thesis flags %4llu P %.3f R %.3f | mixed flags %4llu P %.3f R %.3f\n",
        scene.c_str(),
        static_cast<unsigned long long>(s.mixed.true_positive + s.mixed.false_negative),
        static_cast<unsigned long long>(s.thesis.true_positive + s.thesis.false_positive),
        s.thesis.precision(), s.thesis.recall(),
        static_cast<unsigned long long>(s.mixed.true_positive + s.mixed.false_positive),
        s.mixed.precision(), s.mixed.recall());
    EXPECT_GE(s.mixed.precision(), 0.9) << scene;
    EXPECT_GE(s.mixed.recall(), 0.9) << scene;
    thesis_all += s.thesis;
    mixed_all += s.mixed;
  }
  std::printf("%-24s | thesis P %.3f R %.3f | mixed P %.3f R %.3f\n", "all", thesis_all.precision(),
              thesis_all.recall(), mixed_all.precision(), mixed_all.recall());
  EXPECT_GE(mixed_all.precision(), 0.9);
  EXPECT_GE(mixed_all.recall(), 0.9);
  // The thesis' test only looks for spikes: most mixed pixels lie between their neighbours.
  EXPECT_LT(thesis_all.recall(), mixed_all.recall());
}

}  // namespace
}  // namespace helix::process
