# The acquisition layer: which devices exist (device_spec), the engine and the planner.
helix_library(acquire
  SOURCES
    device_spec.cpp
  PUBLIC_DEPS helix_device helix_sim helix_scene helix_io helix_core Threads::Threads
)
