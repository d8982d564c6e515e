#pragma once
/// The binary geometry of docs/api.md: points.bin, mesh.bin and the live tour preview, laid out so
/// the browser reads them straight into typed arrays (little-endian, 4-byte aligned arrays).

#include <cstdint>
#include <span>
#include <string>

#include "core/grid.hpp"
#include "core/mesh.hpp"

namespace helix::web {

inline constexpr std::uint32_t kGeometryVersion = 1;
inline constexpr std::size_t kPointsHeaderBytes = 64;
inline constexpr std::size_t kMeshHeaderBytes = 64;
inline constexpr std::size_t kTourHeaderBytes = 32;

/// Every valid cell of `grid` (channels x_m, y_m, z_m, valid; amplitude, noisy and segment when
/// present, else 0, 0, −1) as "HXPT" version 1.
std::string encode_points(const Grid& grid);

/// `mesh` with each vertex's amplitude and segment looked up in `grid` through vertex_cell, as
/// "HXMS" version 1.
std::string encode_mesh(const Mesh& mesh, const Grid& grid, int stepsize);

/// One completed tour of the live preview as "HXTR" version 1. `xyz_m` holds 3 × amplitude.size().
std::string encode_tour(int tour, std::span<const float> xyz_m,
                        std::span<const std::uint8_t> amplitude);

}  // namespace helix::web
