helix_library(cli
  SOURCES
    common.cpp
    heap_policy.cpp
    progress.cpp
    simulate_run.cpp
    process_run.cpp
    verb_demo.cpp
    verb_scenes.cpp
    verb_simulate.cpp
    verb_process.cpp
    verb_inspect.cpp
    verb_convert.cpp
    verb_serve.cpp
    verb_acquire.cpp
    verb_plan.cpp
    verb_measure.cpp
  PUBLIC_DEPS helix_web helix_core helix_io helix_acquire helix_process helix_scene helix_sim CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
)

add_executable(helixscan main.cpp)
target_link_libraries(helixscan PRIVATE helix_cli)
helix_target_warnings(helixscan)
