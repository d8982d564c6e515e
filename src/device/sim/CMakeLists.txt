# The virtual rig: motors, warm-up, the simulated HSIF card and the SimDevice. The scene optics
# (sim/scene/, helix_scene) come in only through the BeamSensor contract.
helix_library(sim
  SOURCES
    motors.cpp
    warmup.cpp
    hsif_interface.cpp
    sim_options.cpp
    sim_rig.cpp
    sim_device.cpp
  PUBLIC_DEPS helix_device helix_hsif helix_scene helix_core Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS TBB::tbb
)
