# These tests run the built binary as a user would, so it must be built first.
foreach(t test_inspect test_process_cli test_convert_cli test_scenes_cli test_real_scans_cli
    test_plan_measure_cli test_pipeline_cli)
  helix_test(${t} SOURCES ${t}.cpp LIBS helix_io nlohmann_json::nlohmann_json)
  target_compile_definitions(${t} PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
  add_dependencies(${t} helixscan)
endforeach()
helix_test(test_simulate SOURCES test_simulate.cpp LIBS helix_io helix_scene nlohmann_json::nlohmann_json)
target_compile_definitions(test_simulate PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
add_dependencies(test_simulate helixscan)
helix_test(test_end_to_end SOURCES test_end_to_end.cpp
  LIBS helix_io helix_scene helix_process nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(test_end_to_end PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
add_dependencies(test_end_to_end helixscan)
helix_test(test_register_cli SOURCES test_register_cli.cpp LIBS helix_io nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(test_register_cli PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
add_dependencies(test_register_cli helixscan)
