#pragma once
/// XYZ and CSV writers: one point a line, x y z (metres), amplitude, noisy, segment, tour, count.

#include <ostream>
#include <string>

#include "io/cloud/cloud_view.hpp"

namespace helix::io {

/// XYZ: blank-separated, no header line (what CloudCompare and MeshLab expect of .xyz).
void write_xyz(const std::string& path, const CloudView& cloud);
void write_xyz(std::ostream& out, const CloudView& cloud, const std::string& name = "xyz");

/// CSV: comma-separated after the header x_m,y_m,z_m,amplitude,noisy,segment,tour,count.
void write_csv(const std::string& path, const CloudView& cloud);
void write_csv(std::ostream& out, const CloudView& cloud, const std::string& name = "csv");

}  // namespace helix::io
