helix_library(core
  SOURCES
    error.cpp
    json_read.cpp
    params.cpp
    rig_profile.cpp
    acquisition_params.cpp
    grid.cpp
  PUBLIC_DEPS nlohmann_json::nlohmann_json
  PRIVATE_DEPS TBB::tbb
)
