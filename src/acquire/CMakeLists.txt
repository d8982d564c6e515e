# The acquisition layer: which devices exist (device_spec), the engine and the planner.
helix_library(acquire
  SOURCES
    device_spec.cpp
    block_queue.cpp
    engine.cpp
    live_stats.cpp
    live_preview.cpp
  PUBLIC_DEPS helix_device helix_sim helix_scene helix_io helix_core Threads::Threads
)
