# What runs a whole scan end to end, for the CLI and the web alike: reading it, the pipeline,
# the report (SPEC §4.1) and the output files; registering several scans into one map.
helix_library(app
  SOURCES
    report.cpp
    pipeline_report.cpp
    pipeline_file.cpp
    scan_run.cpp
    scan_outputs.cpp
    map_ply.cpp
    register_run.cpp
  PUBLIC_DEPS helix_process helix_io helix_core nlohmann_json::nlohmann_json Eigen3::Eigen fmt::fmt
  PRIVATE_DEPS TBB::tbb
)
