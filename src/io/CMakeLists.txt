# The file formats, one subfolder per family (docs/formats.md); one library, helix_io.
helix_library(io
  SOURCES
    # shared: whole-file reads and atomic writes, format detection, the raw-scan front door
    file_util.cpp
    raw_scan.cpp
    format_detect.cpp
    text_scan.cpp
    # hxs/: helixscan recordings (chunked, checksummed)
    hxs/hxs_format.cpp
    hxs/hxs_summary.cpp
    hxs/hxs_reader.cpp
    hxs/hxs_writer.cpp
    # thesis/: the thesis' acquisition text and preprocessed text
    thesis/thesis_text.cpp
    thesis/thesis_text_writer.cpp
    thesis/thesis_summary.cpp
    thesis/preprocessed_text.cpp
    # cloud/: point clouds and meshes (PLY, OBJ, PCD, XYZ/CSV)
    cloud/point_cloud.cpp
    cloud/cloud_view.cpp
    cloud/ply_header.cpp
    cloud/ply_reader.cpp
    cloud/ply_summary.cpp
    cloud/ply_writer.cpp
    cloud/obj_writer.cpp
    cloud/pcd_writer.cpp
    cloud/xyz_writer.cpp
    cloud/cloud_writer.cpp
    cloud/pcd_header.cpp
    cloud/pcd_reader.cpp
    cloud/pcd_grid.cpp
    # sensors/: real-sensor organized scans (docs/formats.md "Real-sensor scans read by helixscan")
    sensors/uos3d_reader.cpp
    sensors/pcap_reader.cpp
    sensors/ouster_metadata.cpp
    sensors/ouster_reader.cpp
    sensors/sick_csv_reader.cpp
    sensors/organized_scan.cpp
    sensors/organized_summary.cpp
  PUBLIC_DEPS helix_core
  PRIVATE_DEPS ZLIB::ZLIB liblzf::liblzf TBB::tbb
)
# Unity batches: the readers and writers parse the same std, core and JSON headers; a batch parses
# them once.
set_target_properties(helix_io PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
