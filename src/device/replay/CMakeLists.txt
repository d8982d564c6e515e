# The replay driver: a recording (.hxs) or the thesis' text played back as a Device.
helix_library(replay
  SOURCES
    replay_source.cpp
    replay_device.cpp
  PUBLIC_DEPS helix_device helix_hsif helix_io helix_core Threads::Threads
)
