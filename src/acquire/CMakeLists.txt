# The acquisition layer: the engine, the measurements and the planner, over the Device interface
# only (which devices exist is device/drivers/' business).
helix_library(acquire
  SOURCES
    block_queue.cpp
    recording_sink.cpp
    engine.cpp
    live_stats.cpp
    live_preview.cpp
    planner.cpp
    measure.cpp
  PUBLIC_DEPS helix_device helix_io helix_core Threads::Threads
  PRIVATE_DEPS fmt::fmt
)
# One unity batch: the seven files parse the same device and JSON headers, and compile the same
# template instances, once instead of seven times.
set_target_properties(helix_acquire PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
