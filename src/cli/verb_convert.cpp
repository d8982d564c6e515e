/// `helixscan convert FILE -o FILE.{ply,obj,pcd,xyz,csv,las,txt,hxs}`: between the formats
/// helixscan reads and writes (SPEC §7, §8). A raw scan becomes points through preprocessing
/// (3.3.1); a real-sensor organized scan is already points.

#include <fmt/core.h>

#include <optional>
#include <utility>

#include "cli/common.hpp"
#include "cli/verbs.hpp"
#include "io/cloud/cloud_writer.hpp"
#include "io/cloud/las_writer.hpp"
#include "io/file_util.hpp"
#include "io/format_detect.hpp"
#include "io/hxs/hxs_writer.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/cloud/cloud_view.hpp"
#include "io/cloud/point_cloud.hpp"
#include "io/thesis/preprocessed_text.hpp"
#include "io/raw_scan.hpp"
#include "io/thesis/thesis_text.hpp"
#include "process/pipeline.hpp"
#include "process/preprocess/preprocess.hpp"

namespace helix::cli {

namespace {

struct ConvertArgs {
  std::string input;
  std::string output;
  std::string rig;
  bool preprocessed = false;
  bool ascii = false;
  bool mesh = false;
  io::OusterReadOptions ouster{};  ///< --frame
};

bool is_cloud_extension(const std::string& ext) {
  return ext == "ply" || ext == "obj" || ext == "pcd" || ext == "xyz" || ext == "csv";
}

// Thesis text in, a recording out: the samples become one run from stream index 0. The text
// says nothing of the acquisition, so the header says where the samples came from instead.
void write_recording_from(const io::RawScan& scan, const std::string& output) {
  io::RecordingHeader header;
  header.device.name = "import:" + io::raw_format_name(scan.format);
  header.device.properties["source"] = scan.path;
  header.device.properties["acquisition"] = "unknown (imported from text)";
  header.rig = scan.rig;
  io::RecordingWriter writer;
  writer.open(output, header);
  writer.append(0, 0, scan.samples);
  writer.close();
}

std::string describe(std::size_t n, const char* what) {
  return fmt::format("{} {}", n, what);
}

// --mesh: the scan's grid (preprocessed when raw) through the default stages up to the sharp
// features, written as vertices and faces.
int convert_to_mesh(const ConvertArgs& args, const std::string& ext, io::FileFormat in_format,
                    const std::optional<RigProfile>& rig) {
  if (ext != "ply" && ext != "obj")
    throw Error::usage(args.output, "--mesh writes faces: to .ply or .obj, not ." + ext);
  if (in_format == io::FileFormat::ply)
    throw Error::usage(args.input, "--mesh triangulates a scan's grid; a PLY has none");
  Grid grid;
  if (in_format == io::FileFormat::organized) {
    grid = io::read_organized_scan(args.input, args.ouster);
  } else {
    io::RawScan scan = io::load_raw_scan(args.input, rig);
    // As `helixscan process` runs it: the stages read only the points' channels.
    grid = std::move(process::preprocess_points(std::move(scan.samples), scan.rig).grid);
  }
  process::PipelineOptions options;
  options.stages.erase(options.stages.begin());  // preprocessing is done (or not needed)
  const process::PipelineResult result = process::run_pipeline(grid, options);
  const io::PointCloud cloud = io::cloud_from_grid(grid, &*result.mesh);
  io::write_cloud(args.output, cloud, {args.ascii});
  fmt::print("{} → {}: mesh of {} vertices, {}\n", args.input, args.output, cloud.size(),
             describe(cloud.faces.size(), "triangles"));
  return 0;
}

int run_convert(const ConvertArgs& args) {
  const std::string ext = io::lower_extension(args.output);
  const io::FileFormat in_format = io::detect_format(args.input);
  std::optional<RigProfile> rig;
  if (!args.rig.empty()) rig = resolve_rig_profile(args.rig);
  if (args.preprocessed && ext != "txt")
    throw Error::usage("--preprocessed", "only applies to a .txt output");
  if (args.mesh) return convert_to_mesh(args, ext, in_format, rig);
  // LAS is written from a scan's grid (its returns, times and channels), not from a PLY.
  if (ext == "las" && in_format == io::FileFormat::ply)
    throw Error::usage(args.output,
                       "a LAS file is written from a scan; a PLY converts to .ply, "
                       ".obj, .pcd, .xyz or .csv");

  if (in_format == io::FileFormat::ply) {
    if (!is_cloud_extension(ext))
      throw Error::usage(args.output,
                         "a PLY converts to .ply, .obj, .pcd, .xyz or .csv, not ." + ext);
    const io::PointCloud cloud = io::cloud_from_ply(io::read_ply(args.input));
    io::write_cloud(args.output, cloud, {args.ascii});
    fmt::print("{} → {}: {}, {}\n", args.input, args.output, describe(cloud.size(), "points"),
               describe(cloud.faces.size(), "faces"));
    return 0;
  }

  if (in_format == io::FileFormat::organized) {
    // A real-sensor scan is already Cartesian: its valid cells are the points, in grid order.
    if (!is_cloud_extension(ext) && ext != "las")
      throw Error::usage(args.output,
                         "a real-sensor scan converts to .ply, .obj, .pcd, .xyz, .csv or "
                         ".las, not ." +
                             ext);
    const Grid grid = io::read_organized_scan(args.input, args.ouster);
    std::size_t points = 0;
    if (ext == "las") {
      io::write_las(args.output, grid);
      for (const std::uint8_t v : grid.get<std::uint8_t>(channel::kValid)) points += v != 0;
    } else {
      const io::PointCloud cloud = io::cloud_from_grid(grid);
      io::write_cloud(args.output, cloud, {args.ascii});
      points = cloud.size();
    }
    fmt::print("{} → {}: {} ({} × {} grid), {}\n", args.input, args.output,
               io::describe(io::detect_organized_format(args.input)), grid.rows(), grid.cols(),
               describe(points, "points"));
    return 0;
  }

  io::RawScan scan = io::load_raw_scan(args.input, rig);
  if (is_cloud_extension(ext) || ext == "las" || (ext == "txt" && args.preprocessed)) {
    // Only the points are written: the lean form (no beam angles, E2 or sample counts), which
    // frees the samples once they are summed into cells.
    const process::PreprocessResult pre =
        process::preprocess_points(std::move(scan.samples), scan.rig);
    if (ext == "txt")
      io::write_preprocessed_text(args.output, pre.grid);
    else if (ext == "las")
      io::write_las(args.output, pre.grid);
    else
      io::write_cloud(args.output, io::cloud_from_grid(pre.grid), {args.ascii});
    fmt::print("{} → {}: {} samples, {} tours, {}\n", args.input, args.output, pre.input_samples,
               pre.grid.rows(), describe(pre.points, "points"));
    return 0;
  }
  if (ext == "txt") {
    io::write_thesis_text(args.output, scan.samples, scan.has_temperature);
  } else if (ext == "hxs") {
    if (scan.format == io::FileFormat::hxs)
      throw Error::usage(args.output, "the input is already a .hxs recording");
    write_recording_from(scan, args.output);
  } else {
    throw Error::usage(args.output,
                       "unknown output extension '." + ext +
                           "': expected .ply, .obj, .pcd, .xyz, .csv, .las, .txt or .hxs");
  }
  fmt::print("{} → {}: {}\n", args.input, args.output, describe(scan.samples.size(), "samples"));
  return 0;
}

}  // namespace

void add_convert_verb(CLI::App& app, VerbResult& result) {
  auto args = result.keep(std::make_shared<ConvertArgs>());
  CLI::App* sub = app.add_subcommand(
      "convert",
      "Convert between formats: a raw scan (.hxs, thesis text) to points (.ply .obj .pcd .xyz "
      ".csv .las, through preprocessing), to thesis text (.txt) or to a recording (.hxs); a PLY or "
      "a real-sensor scan (3DTK .3d, Ouster pcap + .json, PCD, SICK scan CSV or CoLa-B "
      ".pcapng.json) to the point formats (LAS 1.4 from a scan only)");
  sub->add_option("input", args->input, "file to convert (recognised by content)")
      ->required();  // a missing one is the reader's exit 3 (docs/errors.md), not usage
  sub->add_option("-o,--output", args->output, "output file; its extension picks the format")
      ->required();
  sub->add_option("--rig", args->rig, "rig profile: ar4000-helical, sick-turntable or a JSON file");
  sub->add_flag("--preprocessed", args->preprocessed,
                "with a .txt output: the preprocessed text (order, x, y, z mm, amplitude) instead "
                "of the acquisition text");
  sub->add_flag("--ascii", args->ascii, "write PLY/PCD as text instead of binary");
  add_param_flags(*sub, args->ouster, io::OusterReadOptions::params(), "Ouster capture");
  sub->add_flag("--mesh", args->mesh,
                "a scan to its mesh (.ply or .obj): processed with the default stages of "
                "`helixscan process` (noise, segmentation, triangulation), faces written");
  sub->callback([args, &result] {
    result.exit_code = run_verb("convert", [&] { return run_convert(*args); });
  });
}

}  // namespace helix::cli
