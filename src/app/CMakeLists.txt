helix_library(app
  SOURCES
    map_ply.cpp
    register_run.cpp
  PUBLIC_DEPS helix_process helix_io helix_core nlohmann_json::nlohmann_json Eigen3::Eigen fmt::fmt
)
