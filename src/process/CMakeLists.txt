helix_library(process
  SOURCES
    preprocess.cpp
    report.cpp
    resolution.cpp
    noise.cpp
    mixed_pixels.cpp
  PUBLIC_DEPS helix_core helix_io nlohmann_json::nlohmann_json
)
