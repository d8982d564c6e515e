#pragma once
/// The options of the noise stage (3.3.2.2), apart from the stage so that its parts (the
/// mixed-pixel test) read them without including the stage.

#include <string>

#include "core/params.hpp"

namespace helix::process {

struct NoiseOptions {
  std::string method = "mixed";  ///< thesis | mixed | off
  // Mixed-pixel test (method `mixed`); docs/processing.md "Noisy points" justifies the defaults.
  double min_angle_deg = 10.0;  ///< veiling angle along a row: beam vs. segment to a neighbour
  double min_angle_vertical_deg = 5.0;  ///< the same between rows
  double min_jump_m = 0.01;             ///< a jump is also at least this long
  double noise_sigmas = 5.0;    ///< ... and this many σ of the range noise at its amplitude
  int max_run_cells = 16;       ///< along a row, runs this short between two jumps can be mixed
  double amplitude_drop = 5.0;  ///< amplitude below the nearer side's by this much confirms a mix

  static const ParamTable<NoiseOptions>& params();
};

}  // namespace helix::process
