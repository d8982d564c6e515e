# The CTI-HSIF library layer (test_hsif_*) and the virtual rig's motion and interface (test_sim_*).
helix_test(test_hsif_encoder SOURCES test_hsif_encoder.cpp LIBS helix_hsif)
helix_test(test_hsif_buffer SOURCES test_hsif_buffer.cpp LIBS helix_hsif)
helix_test(test_hsif_library SOURCES test_hsif_library.cpp LIBS helix_hsif helix_sim)
helix_test(test_sim_motors SOURCES test_sim_motors.cpp LIBS helix_sim)
helix_test(test_sim_warmup SOURCES test_sim_warmup.cpp LIBS helix_sim)
helix_test(test_sim_device SOURCES test_sim_device.cpp LIBS helix_sim)
helix_test(test_sim_table_2_6 SOURCES test_sim_table_2_6.cpp LIBS helix_sim)
helix_test(test_sim_scenes SOURCES test_sim_scenes.cpp LIBS helix_sim helix_scene)
# Virtual rig: scenes, ray casting, optics, ground truth (src/device/sim/scene/).
helix_test(test_scene_file SOURCES test_scene_file.cpp LIBS helix_scene)
helix_test(test_scene_builtin SOURCES test_scene_builtin.cpp LIBS helix_scene)
helix_test(test_scene_raycast SOURCES test_scene_raycast.cpp LIBS helix_scene Threads::Threads)
helix_test(test_scene_truth SOURCES test_scene_truth.cpp LIBS helix_scene helix_io)
helix_test(test_optics_model SOURCES test_optics_model.cpp LIBS helix_scene)
helix_test(test_optics_footprint SOURCES test_optics_footprint.cpp LIBS helix_scene)
helix_test(test_sim_parallel SOURCES test_sim_parallel.cpp LIBS helix_sim helix_scene)
helix_test(test_replay SOURCES test_replay.cpp LIBS helix_replay helix_io)
# The SICK driver: CoLa-B codec and telegram decoder, and the device against an emulator built from
# the shared TiM781S conversation.
helix_test(test_sick_cola SOURCES test_sick_cola.cpp sick_emulator.cpp
  LIBS helix_sick nlohmann_json::nlohmann_json)
helix_test(test_sick_device SOURCES test_sick_device.cpp sick_emulator.cpp
  LIBS helix_sick nlohmann_json::nlohmann_json)
# The device catalog: every spec prefix, the unknown-prefix message, scene and replay listing.
helix_test(test_catalog SOURCES test_catalog.cpp LIBS helix_drivers)
