helix_library(process
  SOURCES
    preprocess.cpp
    report.cpp
    plane_fit.cpp
    breakpoints.cpp
    segment_options.cpp
    environment.cpp
    segment.cpp
    segment_report.cpp
  PUBLIC_DEPS helix_core helix_io nlohmann_json::nlohmann_json Eigen3::Eigen
)
