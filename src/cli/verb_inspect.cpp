/// `helixscan inspect FILE [--json]`: what a file holds; for a recording, what survived (SPEC
/// §2.4).

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common.hpp"
#include "cli/verbs.hpp"
#include "core/error.hpp"
#include "io/cloud/ply_summary.hpp"
#include "io/format_detect.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "io/hxs/hxs_summary.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/sensors/organized_summary.hpp"
#include "io/thesis/thesis_summary.hpp"

namespace helix::cli {

namespace {

struct InspectOptions {
  std::string file;
  bool json = false;
  io::OusterReadOptions ouster{};  ///< --frame
};

std::string count_or_unknown(const nlohmann::json& n) {
  return n.is_null() ? "an unknown number of" : std::to_string(n.get<std::uint64_t>());
}

void print_device(const nlohmann::json& device) {
  std::string props;
  for (const auto& [key, value] : device.at("properties").items())
    props += (props.empty() ? "" : ", ") + key + "=" + value.get<std::string>();
  fmt::print("device          {}{}\n", device.at("name").get<std::string>(),
             props.empty() ? "" : " (" + props + ")");
}

void print_acquisition(const nlohmann::json& s) {
  const auto& a = s.at("acquisition");
  const std::string actual = s.at("actual_sample_rate_hz").is_null()
                                 ? "none"
                                 : fmt::format("{:g}", s.at("actual_sample_rate_hz").get<double>());
  fmt::print(
      "acquisition     sample rate {:g} Hz (actual {} Hz), buffer {} samples, callback "
      "threshold {} samples\n",
      a.at("sample_rate_hz").get<double>(), actual, a.at("buffer_size_samples").get<std::int64_t>(),
      a.at("callback_threshold_samples").get<std::int64_t>());
  fmt::print(
      "                range filter {} ({:g}..{:g} m), sampling time {:g} s, vertical range "
      "{:g} deg, scanner {:g} deg/s, mirror {:g} deg/min\n",
      a.at("filter_enabled").get<bool>() ? "on" : "off", a.at("min_range_m").get<double>(),
      a.at("max_range_m").get<double>(), a.at("sampling_time_s").get<double>(),
      a.at("vertical_range_deg").get<double>(), a.at("scanner_speed_deg_s").get<double>(),
      a.at("mirror_speed_deg_min").get<double>());
}

void print_recovery(const nlohmann::json& s) {
  const auto& rec = s.at("recovery");
  if (rec.at("clean_close").get<bool>())
    fmt::print("closed          cleanly (end chunk present; totals {})\n",
               rec.at("end_totals_match").get<bool>() ? "match" : "DO NOT match what was read");
  else
    fmt::print("closed          NOT cleanly: no end chunk (the recording was cut short)\n");
  fmt::print(
      "recovered       {} complete chunks, bytes {}..{} of {}\n",
      rec.at("complete_chunks").get<std::uint64_t>(), rec.at("header_bytes").get<std::uint64_t>(),
      rec.at("good_end_offset").get<std::uint64_t>(), rec.at("file_bytes").get<std::uint64_t>());
  if (rec.at("intact").get<bool>()) {
    fmt::print("lost            nothing: every chunk is intact\n");
    return;
  }
  if (const auto& t = rec.at("trailing"); !t.is_null())
    fmt::print("lost            {} bytes at byte {}: {}; {} samples lost\n",
               t.at("bytes").get<std::uint64_t>(), t.at("offset").get<std::uint64_t>(),
               t.at("reason").get<std::string>(), count_or_unknown(t.at("cut_chunk_samples")));
  // A badly damaged file can have thousands of regions; --json lists them all.
  constexpr std::size_t kMaxListed = 20;
  const auto& damaged = rec.at("damaged");
  for (std::size_t i = 0; i < damaged.size() && i < kMaxListed; ++i) {
    const auto& d = damaged[i];
    fmt::print("damaged         {} bytes at byte {}: {}; {} samples lost\n",
               d.at("bytes").get<std::uint64_t>(), d.at("offset").get<std::uint64_t>(),
               d.at("reason").get<std::string>(), count_or_unknown(d.at("samples_lost")));
  }
  if (damaged.size() > kMaxListed)
    fmt::print("                ... and {} more damaged regions (--json lists them all)\n",
               damaged.size() - kMaxListed);
  if (rec.at("missing_samples").get<std::uint64_t>() > 0)
    fmt::print(
        "missing         {} stream indices between the first and last chunk read have "
        "neither a sample nor a gap record\n",
        rec.at("missing_samples").get<std::uint64_t>());
}

void print_recording(const nlohmann::json& s) {
  fmt::print("file            {} ({} bytes)\n", s.at("file").get<std::string>(),
             s.at("bytes").get<std::uint64_t>());
  fmt::print("format          helixscan recording (.hxs) version {}, written by {}\n",
             s.at("format_version").get<std::uint32_t>(), s.at("software").get<std::string>());
  if (!s.at("start_time_utc").get<std::string>().empty())
    fmt::print("started         {}\n", s.at("start_time_utc").get<std::string>());
  print_device(s.at("device"));
  fmt::print("rig profile     {}\n", s.at("rig_profile").at("name").get<std::string>());
  print_acquisition(s);
  const auto& c = s.at("chunks");
  fmt::print("chunks          {} ({} sample, {} gap, {} end)\n", c.at("total").get<std::uint64_t>(),
             c.at("samples").get<std::uint64_t>(), c.at("gaps").get<std::uint64_t>(),
             c.at("end").get<int>());
  fmt::print("samples         {}\n", s.at("samples").get<std::uint64_t>());
  fmt::print("gaps            {} ({} samples lost during acquisition)\n",
             s.at("gaps").get<std::uint64_t>(), s.at("lost_samples").get<std::uint64_t>());
  if (!s.at("first_sample_time_ns").is_null()) {
    const std::string rate =
        s.at("measured_sample_rate_hz").is_null()
            ? ""
            : fmt::format(", {:.1f} samples/s", s.at("measured_sample_rate_hz").get<double>());
    fmt::print("time            {:.6f} s .. {:.6f} s ({:.3f} s{}), stream indices {}..{}\n",
               s.at("first_sample_time_ns").get<double>() * 1e-9,
               s.at("last_sample_time_ns").get<double>() * 1e-9, s.at("duration_s").get<double>(),
               rate, s.at("first_sample_index").get<std::uint64_t>(),
               s.at("end_sample_index").get<std::uint64_t>() - 1);
  }
  print_recovery(s);
}

void print_text(const nlohmann::json& s) {
  fmt::print("file            {} ({} bytes)\n", s.at("file").get<std::string>(),
             s.at("bytes").get<std::uint64_t>());
  std::string cols;
  for (const auto& c : s.at("columns")) {
    if (!cols.empty()) cols += ' ';
    cols += c.get<std::string>();
  }
  fmt::print("format          thesis acquisition text, columns {}{}\n", cols,
             s.at("columns_from_header").get<bool>() ? " (named by the header)" : "");
  fmt::print("lines           {} samples from line {}; {} header, {} comment, {} blank\n",
             s.at("samples").get<std::uint64_t>(), s.at("first_data_line").get<std::uint64_t>(),
             s.at("header_lines").get<std::uint64_t>(), s.at("comment_lines").get<std::uint64_t>(),
             s.at("blank_lines").get<std::uint64_t>());
  if (!s.contains("tours")) return;
  fmt::print("range           {:.3f} .. {:.3f} mm\n", s["range_mm"][0].get<double>(),
             s["range_mm"][1].get<double>());
  const double e2_from = s["e2_deg"][0].get<double>(), e2_to = s["e2_deg"][1].get<double>();
  fmt::print("E2 angle        {:.6f} .. {:.6f} deg ({:.6f} deg of mirror turn{})\n", e2_from, e2_to,
             s["e2_sweep_deg"].get<double>(), e2_from > e2_to ? ", through the index at 0" : "");
  fmt::print("amplitude       {} .. {}\n", s["amplitude"][0].get<int>(),
             s["amplitude"][1].get<int>());
  fmt::print("tours           {}\n", s.at("tours").get<std::uint64_t>());
  fmt::print("jumps           {} (largest {} counts; Eq. 3.20 with 6152 counts/rev)\n",
             s.at("jumps").get<std::uint64_t>(), s.at("max_jump_counts").get<std::uint32_t>());
}

void print_ply(const nlohmann::json& s) {
  fmt::print("file            {} ({} bytes)\n", s.at("file").get<std::string>(),
             s.at("bytes").get<std::uint64_t>());
  fmt::print("format          PLY, {}\n", s.at("encoding").get<std::string>());
  for (const auto& e : s.at("elements")) {
    std::string props;
    for (const auto& p : e.at("properties")) {
      if (!props.empty()) props += ' ';
      props += p.get<std::string>();
    }
    fmt::print("element         {} × {}: {}\n", e.at("name").get<std::string>(),
               e.at("count").get<std::uint64_t>(), props);
  }
  fmt::print("read            {} vertices, {} faces ({} triangles)\n",
             s.at("vertices").get<std::uint64_t>(), s.at("faces").get<std::uint64_t>(),
             s.at("triangles").get<std::uint64_t>());
}

void print_organized(const nlohmann::json& s) {
  fmt::print("file            {} ({} bytes)\n", s.at("file").get<std::string>(),
             s.at("bytes").get<std::uint64_t>());
  fmt::print("format          {}, organized ({})\n", s.at("description").get<std::string>(),
             s.at("format").get<std::string>());
  fmt::print("grid            {} × {} (rows × cols), {} valid points of {} cells\n",
             s.at("rows").get<std::uint64_t>(), s.at("cols").get<std::uint64_t>(),
             s.at("valid_points").get<std::uint64_t>(), s.at("cells").get<std::uint64_t>());
  std::string channels;
  for (const auto& c : s.at("channels"))
    channels += (channels.empty() ? "" : " ") + c.at("name").get<std::string>() + ":" +
                c.at("type").get<std::string>();
  fmt::print("channels        {}\n", channels);
  if (const auto& e = s.at("extents_m"); !e.is_null())
    fmt::print("extents         x {:.3f} .. {:.3f}, y {:.3f} .. {:.3f}, z {:.3f} .. {:.3f} m\n",
               e["x"][0].get<double>(), e["x"][1].get<double>(), e["y"][0].get<double>(),
               e["y"][1].get<double>(), e["z"][0].get<double>(), e["z"][1].get<double>());
  if (const auto& r = s.at("range_m"); !r.is_null())
    fmt::print("range           {:.3f} .. {:.3f} m\n", r[0].get<double>(), r[1].get<double>());
}

int inspect(const InspectOptions& o) {
  const io::FileFormat format = io::detect_format(o.file);
  if (format == io::FileFormat::organized) {
    const nlohmann::json summary = io::organized_summary(
        io::read_organized_scan(o.file, o.ouster), io::detect_organized_format(o.file), o.file);
    if (o.json)
      print_json(summary);
    else
      print_organized(summary);
    return 0;
  }
  if (format == io::FileFormat::hxs) {
    const nlohmann::json summary = io::recording_summary(io::read_recording(o.file), o.file);
    if (o.json)
      print_json(summary);
    else
      print_recording(summary);
    return 0;
  }
  if (format == io::FileFormat::unknown)
    throw Error::input(o.file, io::unreadable_format_reason(o.file));
  const nlohmann::json summary =
      format == io::FileFormat::ply
          ? io::ply_summary(io::read_ply(o.file), o.file)
          : io::thesis_text_summary(io::read_thesis_text(o.file, default_rig_profile()), o.file);
  if (o.json)
    print_json(summary);
  else if (format == io::FileFormat::ply)
    print_ply(summary);
  else
    print_text(summary);
  return 0;
}

}  // namespace

void add_inspect_verb(CLI::App& app, VerbResult& result) {
  auto options = result.keep(std::make_shared<InspectOptions>());
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Describe a file; for a recording: header, chunks, samples, gaps, and what a cut "
      "or damaged recording still holds");
  cmd->add_option("FILE", options->file,
                  "recording (.hxs), thesis text, PLY, or a real-sensor scan: 3DTK .3d, Ouster "
                  "pcap (+ .json), PCD, SICK scan CSV or CoLa-B .pcapng.json (by content)")
      ->required();
  cmd->add_flag("--json", options->json, "print the description as JSON");
  add_param_flags(*cmd, options->ouster, io::OusterReadOptions::params(), "Ouster capture");
  cmd->callback([&result, options] {
    result.exit_code = run_verb("inspect", [&] { return inspect(*options); });
  });
}

}  // namespace helix::cli
