# Stages over the grid, grouped by the thesis' sections (3.3.1 preprocessing, 3.3.2.x the rest),
# with the pipeline and the stage registry at the top. No file I/O and no report files here
# (those are src/app/).
helix_library(process
  SOURCES
    preprocess/preprocess.cpp
    preprocess/range_filter.cpp
    preprocess/sample_stream.cpp
    preprocess/resolution.cpp
    noise/noise.cpp
    noise/mixed_pixels.cpp
    segment/plane_fit.cpp
    segment/breakpoints.cpp
    segment/segment_options.cpp
    segment/environment.cpp
    segment/inlier_parts.cpp
    segment/segment.cpp
    segment/segment_report.cpp
    mesh/triangulate.cpp
    mesh/scan_scale.cpp
    mesh/manifold.cpp
    mesh/sharp_edges.cpp
    mesh/line_fit.cpp
    stage_registry.cpp
    pipeline.cpp
    register/oriented_points.cpp
    register/point_tree.cpp
    register/icp.cpp
    register/pose_graph.cpp
    register/register_scans.cpp
    register/map_integration.cpp
  PUBLIC_DEPS helix_core nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE_DEPS TBB::tbb
)
