#pragma once
/// The thesis' preprocessing program (3.3.1) as one stage: jump check, repeat averaging, tours at
/// the RawE1 wrap, polar → Cartesian, into an organized helix Grid. A missing encoder position is
/// an empty cell (a hole), never a shift. E2 is averaged across its 360° → 0° wrap (channel e2_deg
/// in [0, 360)); Q2 is the beam's elevation from the mirror's signed turn (E2 ≥ 180° counts as E2 −
/// 360°).

#include <cstdint>
#include <span>
#include <vector>

#include "core/grid.hpp"
#include "core/jump_counter.hpp"
#include "core/params.hpp"
#include "core/rig_profile.hpp"
#include "core/sample.hpp"
#include "process/stage.hpp"

namespace helix::process {

struct PreprocessOptions {
  int max_reported_jumps = 20;  ///< jump positions kept for the report (the count stays exact)
  /// The range filter (process/preprocess/range_filter.hpp), applied by run_pipeline to every
  /// grid, organized scans too. 0.15 m: nearer returns are the scanner's own mount or robot
  /// (Kurt3D's body at 10 cm), never a scene the supported sensors resolve.
  double min_range_m = 0.15;
  double max_range_m = 0;  ///< 0 = no maximum

  static const ParamTable<PreprocessOptions>& params();
};

struct PreprocessResult {
  Grid grid;  ///< rows = tours, cols = azimuth counts; channels of grid.hpp
  JumpReport jumps;
  std::uint64_t input_samples = 0;
  std::uint64_t averaged_from_samples = 0;  ///< samples with a range that went into points
  std::uint64_t no_range_samples = 0;       ///< placed, but range 0 / filtered / weak: no point
  std::uint64_t unplaced_samples = 0;       ///< encoder unknown, RawE1 outside 1..N, or damaged
  std::uint64_t damaged_samples = 0;        ///< of those, damaged (is_damaged, core/sample.hpp)
  std::uint64_t points = 0;                 ///< cells with a valid point
};

/// Runs 3.3.1 on a sample stream in acquisition order. The grid holds every channel of
/// grid.hpp preprocessing makes: range_m, e2_deg, amplitude, samples, q1_rad, q2_rad, x_m, y_m,
/// z_m, valid.
PreprocessResult preprocess(std::span<const Sample> samples, const RigProfile& rig,
                            const PreprocessOptions& options = {});

/// The same for a whole scan at the least peak memory, as `helixscan process` and the web run it:
/// takes the samples over and frees them once they are summed into cells (before the coordinates
/// are allocated), and leaves only the channels the stages and outputs read — range_m, amplitude,
/// x_m, y_m, z_m, valid — so the beam angles, E2 and per-cell sample counts are never allocated
/// (28 bytes a cell). The points and the report figures are those of the overload above.
PreprocessResult preprocess_points(std::vector<Sample>&& samples, const RigProfile& rig,
                                   const PreprocessOptions& options = {});

/// The pipeline's "preprocess" stage (3.3.1): its options only; the caller runs it on the samples.
const StageDef& preprocess_stage();

}  // namespace helix::process
