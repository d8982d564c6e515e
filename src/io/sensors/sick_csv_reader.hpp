#pragma once
/// Decoded SICK 2D scans (one scan a line: `counter;device_time_us;start_deg;step_deg;n;n ranges
/// (mm, 0 = no echo);n RSSI`, as tim781s_scans.csv holds them) into an organized, non-helix Grid:
/// one row per scan (a 2D scanner over time), one column per beam.

#include <string>
#include <string_view>

#include "core/grid.hpp"

namespace helix::io {

/// Channels: range_m (0 where no echo), amplitude (16-bit RSSI / 257, so 0..255), q1_rad
/// (= 90° − SICK angle: SICK's 90° straight ahead becomes our Q1 = 0, its 180° (left) our −90°),
/// x_m = r cos Q1, z_m = r sin Q1 (the scan plane is our horizontal plane), y_m = 0, valid;
/// col_step_rad = the step. Every scan must have the same n, start and step. '#' lines and
/// blank lines are skipped. Throws Error::input naming "file:line" and the field.
Grid read_sick_csv(const std::string& path);
Grid read_sick_csv_bytes(std::string_view bytes, const std::string& name);

/// True when the first line that is not a comment looks like such a scan (field 5 = n and
/// 5 + 2n fields); used to recognise the format by content.
bool looks_like_sick_csv(std::string_view head);

}  // namespace helix::io
