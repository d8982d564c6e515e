#include "io/sensors/ouster_profile.hpp"

#include <array>

#include "io/byte_order.hpp"

namespace helix::io {

namespace {

// clang-format off
// {offset, bytes, mask, shift} per field; {} = absent. The 15-bit ranges count 8 mm steps (shift
// −3), the low-data near-IR byte counts 16 (shift −4 of the byte, or >> 4 of its u16 word).
constexpr std::array<OusterLayout, 6> kLayouts{{
    {OusterProfile::legacy, "LEGACY", 12,
     /*range*/ {0, 4, 0x000fffff, 0}, /*reflectivity*/ {4, 2, 0, 0}, /*signal*/ {6, 2, 0, 0},
     /*near_ir*/ {8, 2, 0, 0}, {}, {}, {}, 2},
    {OusterProfile::rng19_rfl8_sig16_nir16, "RNG19_RFL8_SIG16_NIR16", 12,
     {0, 4, 0x0007ffff, 0}, {4, 1, 0, 0}, {6, 2, 0, 0}, {8, 2, 0, 0}, {}, {}, {}, 1},
    {OusterProfile::rng19_rfl8_sig16_nir16_dual, "RNG19_RFL8_SIG16_NIR16_DUAL", 16,
     {0, 4, 0x0007ffff, 0}, {3, 1, 0, 0}, {8, 2, 0, 0}, {12, 2, 0, 0},
     /*range2*/ {4, 4, 0x0007ffff, 0}, /*reflectivity2*/ {7, 1, 0, 0}, /*signal2*/ {10, 2, 0, 0},
     1},
    {OusterProfile::rng15_rfl8_nir8, "RNG15_RFL8_NIR8", 4,
     {0, 4, 0x7fff, -3}, {2, 1, 0, 0}, {}, {2, 2, 0xff00, 4}, {}, {}, {}, 1},
    // The dual layout with a fifth word (raw data) after the near-IR.
    {OusterProfile::five_word_pixel, "FIVE_WORD_PIXEL", 20,
     {0, 4, 0x0007ffff, 0}, {3, 1, 0, 0}, {8, 2, 0, 0}, {12, 2, 0, 0},
     {4, 4, 0x0007ffff, 0}, {7, 1, 0, 0}, {10, 2, 0, 0}, 1},
    {OusterProfile::fusa_rng15_rfl8_nir8_dual, "FUSA_RNG15_RFL8_NIR8_DUAL", 8,
     {0, 4, 0x7fff, -3}, {2, 1, 0, 0}, {}, {3, 1, 0xff, -4},
     {4, 4, 0x7fff, -3}, {6, 1, 0, 0}, {}, 1},
}};
// clang-format on

}  // namespace

std::uint32_t OusterLayout::frame_id(const unsigned char* packet) const {
  if (legacy()) return le::get_u16(packet + 10);
  if (profile == OusterProfile::fusa_rng15_rfl8_nir8_dual) return le::get_u32(packet + 4);
  return le::get_u16(packet + 2);
}

std::uint32_t OusterLayout::column_status(const unsigned char* column, std::size_t pixels) const {
  if (legacy()) return le::get_u32(column + column_bytes(pixels) - 4);
  return le::get_u16(column + 10);
}

const OusterLayout* find_ouster_layout(std::string_view name) {
  for (const OusterLayout& l : kLayouts)
    if (l.name == name) return &l;
  return nullptr;
}

const OusterLayout& ouster_layout(OusterProfile profile) {
  return kLayouts[static_cast<std::size_t>(profile)];
}

std::string ouster_profile_names() {
  std::string s;
  for (const OusterLayout& l : kLayouts) {
    if (!s.empty()) s += ", ";
    s += l.name;
  }
  return s;
}

}  // namespace helix::io
