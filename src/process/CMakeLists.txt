helix_library(process
  SOURCES
    preprocess.cpp
    report.cpp
  PUBLIC_DEPS helix_core helix_io nlohmann_json::nlohmann_json
)
