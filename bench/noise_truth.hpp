#pragma once
/// Noise detection against the virtual rig's ground truth, shared by tests/process/test_noise_truth
/// and bench/bench_noise: simulate a chapter-4 scene, preprocess it, give each grid cell the truth
/// of the samples averaged into it, and score the `noisy` channel (precision and recall).

#include <cstdint>
#include <string>
#include <vector>

#include "core/acquisition_params.hpp"
#include "process/preprocess/preprocess.hpp"

namespace helix::test {

/// The acquisition of the thesis' case studies (chapter 4, the demo's defaults): mirror
/// 100 °/min, scanner 450 °/s, 15 000 samples/s, 10 s — 33.3° of elevation from −16.7°.
AcquisitionParams chapter4_params();

/// The chapter-4 scenes with depth edges: tilted boards, boards meeting at 45/60/90°, two
/// objects, cylinder (and the flat board).
std::vector<std::string> noise_truth_scenes();

/// Truth of a grid cell. A cell is a mixed pixel when one of the samples averaged into it is a
/// mixed pixel in the truth, or its samples hit different surfaces whose true ranges are more than
/// the optics' mixed threshold (2 cm) apart — repeat averaging (Table 3.4) mixes those as the
/// footprint does. It is scored as mixed when its averaged range also lies more than that
/// threshold from the true range of every one of its samples (the point floats off the surfaces);
/// a mixed cell whose point still lies on a true surface (a concave corner, a sliver of the
/// footprint on a surface just behind) is left unscored: no range test can see it, and keeping it
/// costs nothing.
enum CellTruth : std::uint8_t { kClean = 0, kMixed = 1, kUnscored = 2 };

struct TruthScan {
  process::PreprocessResult pre;
  std::vector<std::uint8_t> truth;  ///< CellTruth per cell
};

/// Simulates `scene` (a built-in name) with `params` and seed, keeping the truth.
TruthScan simulate_truth_scan(const std::string& scene, const AcquisitionParams& params,
                              std::int64_t seed = 1);

struct PrecisionRecall {
  std::uint64_t true_positive = 0, false_positive = 0, false_negative = 0;
  double precision() const;  ///< 1 when nothing is flagged
  double recall() const;     ///< 1 when nothing is to be found
  PrecisionRecall& operator+=(const PrecisionRecall& o);
};

/// Scores channel `noisy` of `grid` against `truth` (CellTruth) over the valid, scored cells.
PrecisionRecall score_noise(const Grid& grid, const std::vector<std::uint8_t>& truth);

}  // namespace helix::test
