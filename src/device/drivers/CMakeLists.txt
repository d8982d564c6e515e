# The device catalog: every driver's spec prefix, help and factory (catalog.cpp), and the
# adapters of the sim:, replay: and sick: drivers. The only target that links every driver; acquire
# sees the Device interface only.
helix_library(drivers
  SOURCES
    catalog.cpp
    sim_driver.cpp
    replay_driver.cpp
    sick_driver.cpp
  PUBLIC_DEPS helix_device helix_sim helix_scene helix_replay helix_sick helix_io helix_core
)
