# The acquisition engine (issue 5): stand-in devices, the virtual rig, the live preview.
helix_test(test_engine SOURCES test_engine.cpp LIBS helix_acquire)
helix_test(test_engine_queue SOURCES test_engine_queue.cpp LIBS helix_acquire)
helix_test(test_engine_sim SOURCES test_engine_sim.cpp LIBS helix_acquire helix_drivers)
helix_test(test_engine_preview SOURCES test_engine_preview.cpp LIBS helix_acquire helix_drivers helix_process)
# `helixscan acquire` as a user runs it: JSON lines, Ctrl-C, kill -9, exit codes.
helix_test(test_acquire_cli SOURCES test_acquire_cli.cpp LIBS helix_io nlohmann_json::nlohmann_json)
target_compile_definitions(test_acquire_cli PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
add_dependencies(test_acquire_cli helixscan)
helix_test(test_planner SOURCES test_planner.cpp LIBS helix_acquire)
helix_test(test_measure SOURCES test_measure.cpp LIBS helix_acquire helix_drivers)
helix_test(test_option_tables SOURCES test_option_tables.cpp LIBS helix_acquire)
