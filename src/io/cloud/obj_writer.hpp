#pragma once
/// Wavefront OBJ writer: `v x y z` (metres) per vertex, `f a b c` (1-based) per triangle.

#include <ostream>
#include <string>

#include "io/cloud/cloud_view.hpp"

namespace helix::io {

/// Attributes other than positions are not written (OBJ has no place for them).
void write_obj(const std::string& path, const CloudView& cloud);
void write_obj(std::ostream& out, const CloudView& cloud, const std::string& name = "obj");

}  // namespace helix::io
