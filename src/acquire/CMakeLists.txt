# The acquisition layer: which devices exist (device_spec), the engine and the planner.
helix_library(acquire
  SOURCES
    device_spec.cpp
    block_queue.cpp
    engine.cpp
    live_stats.cpp
    live_preview.cpp
    planner.cpp
    measure.cpp
  PUBLIC_DEPS helix_device helix_sim helix_replay helix_sick helix_scene helix_io helix_core Threads::Threads
  PRIVATE_DEPS fmt::fmt
)
# One unity batch: the seven files parse the same device, scene and JSON headers, and compile the
# same template instances, once instead of seven times.
set_target_properties(helix_acquire PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
