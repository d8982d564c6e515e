#pragma once
/// The options of segmentation (3.2.2, 3.3.2.3) and their text form, apart from the stage so that
/// its parts (the cells, the environment search) read them without including the stage.

#include <string>

#include "core/params.hpp"

namespace helix::process {

struct SegmentOptions {
  std::string method = "constant";  ///< constant|dietmayer|santos|lee|abd
  // The thesis picks a constant D_thd (3.3.2.3) without giving its value; 5 cm joins the points
  // of one surface at the chapter-4 ranges and splits a board from the wall behind it.
  double threshold_m = 0.05;   ///< constant: D_thd
  double c0_m = 0.05;          ///< dietmayer, santos: C0 of Eqs. 3.2 / 3.3
  double beta_deg = 60.0;      ///< santos: β of Eq. 3.3
  double lee_ratio = 0.02;     ///< lee: threshold on |r_i − r_i+1| / (r_i + r_i+1), Eq. 3.4
  double lambda_deg = 10.0;    ///< abd: λ of Eq. 3.5 (Borges & Aldon)
  double sigma_r_m = 0.01;     ///< abd: σ_r of Eq. 3.5
  int min_object_points = 20;  ///< smaller components get no object (segment −1)
  // Environment: planes found in the whole scan whose extent exceeds any object's.
  int env_max_planes = 8;            ///< at most this many environment planes
  double env_min_extent_m = 2.0;     ///< a plane this long (robust 1–99 % extent) is environment
  double env_extent_fraction = 0.3;  ///< ... or this fraction of the scan's own extent, if less
  double env_tolerance_m = 0.03;     ///< a point this close to an environment plane belongs to it
  double plane_rms_fraction = 0.02;  ///< shape "plane" when rms ≤ this × the object's width
  int seed = 1;                      ///< RANSAC's random generator

  static const ParamTable<SegmentOptions>& params();
};

/// "METHOD[:key=value,...]", e.g. "dietmayer:c0=0.08" or "lee:ratio=0.03,min_object_points=50".
/// Keys are the table's (`c0_m`) or the same without the unit (`c0`); `threshold` is the chosen
/// method's own threshold. Throws Error::usage naming the spec and what was expected for an
/// unknown method, a key the method does not have, or a value that is not a number in range.
SegmentOptions parse_segment_spec(const std::string& spec);

}  // namespace helix::process
