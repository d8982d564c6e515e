helix_library(io
  SOURCES
    file_util.cpp
    raw_scan.cpp
    format_detect.cpp
    hxs_format.cpp
    hxs_summary.cpp
    hxs_reader.cpp
    hxs_writer.cpp
    # thesis text formats, point clouds (PLY/OBJ/PCD/XYZ)
    text_scan.cpp
    thesis_text.cpp
    thesis_text_writer.cpp
    preprocessed_text.cpp
    point_cloud.cpp
    cloud_view.cpp
    ply_header.cpp
    ply_reader.cpp
    ply_writer.cpp
    obj_writer.cpp
    pcd_writer.cpp
    xyz_writer.cpp
    cloud_writer.cpp
    # real-sensor organized scans (docs/formats.md "Real-sensor scans read by helixscan")
    uos3d_reader.cpp
    pose_files.cpp
    pcap_reader.cpp
    ouster_metadata.cpp
    ouster_reader.cpp
    pcd_header.cpp
    pcd_reader.cpp
    pcd_grid.cpp
    sick_csv_reader.cpp
    organized_scan.cpp
    organized_summary.cpp
  PUBLIC_DEPS helix_core
  PRIVATE_DEPS ZLIB::ZLIB liblzf::liblzf TBB::tbb
)
# Unity batches: the readers and writers parse the same std, core and JSON headers; a batch parses
# them once. A file stays apart when a helper of its anonymous namespace has the name and
# signature of one in its batch (preprocessed_text.cpp's fail(), as thesis_text.cpp's).
set_target_properties(helix_io PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
set_source_files_properties(preprocessed_text.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
