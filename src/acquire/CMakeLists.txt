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
  PUBLIC_DEPS helix_device helix_sim helix_replay helix_scene helix_io helix_core Threads::Threads
  PRIVATE_DEPS fmt::fmt
)
