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
    verb_register.cpp
    verb_serve.cpp
    verb_acquire.cpp
    verb_plan.cpp
    verb_measure.cpp
    verbs.cpp
  PUBLIC_DEPS helix_web helix_core helix_io helix_acquire helix_drivers helix_app helix_process CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
)

add_executable(helixscan main.cpp)
target_link_libraries(helixscan PRIVATE helix_cli)
helix_target_warnings(helixscan)

# Every file here parses CLI11 2.1.2 (header-only in Debian, no precompiled mode) and compiles its
# namespace-scope validators again (about 10 s a file at -O3, most of the library's build): the
# files are compiled in two unity batches instead, so CLI11 is compiled twice, not 15 times.
set_target_properties(helix_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
