helix_library(process
  SOURCES
    preprocess.cpp
    preprocess/range_filter.cpp
    sample_stream.cpp
    report.cpp
    resolution.cpp
    noise.cpp
    plane_fit.cpp
    breakpoints.cpp
    segment_options.cpp
    environment.cpp
    inlier_parts.cpp
    segment.cpp
    triangulate.cpp
    mesh/scan_scale.cpp
    mesh/manifold.cpp
    sharp_edges.cpp
    line_fit.cpp
    mixed_pixels.cpp
    pipeline.cpp
    pipeline_report.cpp
    segment_report.cpp
    scan_run.cpp
    scan_outputs.cpp
  PUBLIC_DEPS helix_core helix_io nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb
)
