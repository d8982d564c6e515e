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
helix_test(test_stage_flags SOURCES test_stage_flags.cpp LIBS helix_cli)
# Walks the CLI11 app main builds (cli/verbs.cpp) in-process.
helix_test(test_flags SOURCES test_flags.cpp LIBS helix_cli)
# Hostile inputs under an address-space and a time limit (issue 17).
helix_test(test_hostile_inputs SOURCES test_hostile_inputs.cpp LIBS helix_io)
target_compile_definitions(test_hostile_inputs PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
add_dependencies(test_hostile_inputs helixscan)
# LAS export read back by loaders.gl under node (web/node_modules, `npm ci`).
find_program(HELIX_NODE node)
if(NOT HELIX_NODE)
  set(HELIX_NODE node)
endif()
helix_test(test_las_cli SOURCES test_las_cli.cpp LIBS helix_io nlohmann_json::nlohmann_json)
target_compile_definitions(test_las_cli PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>"
  HELIX_NODE="${HELIX_NODE}")
add_dependencies(test_las_cli helixscan)
# `acquire --device sick:` against the emulator of the shared TiM781S conversation.
helix_test(test_sick_cli SOURCES test_sick_cli.cpp ${PROJECT_SOURCE_DIR}/tests/device/sick_emulator.cpp
  LIBS helix_io helix_sick nlohmann_json::nlohmann_json)
target_compile_definitions(test_sick_cli PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
add_dependencies(test_sick_cli helixscan)
helix_test(test_register_cli SOURCES test_register_cli.cpp LIBS helix_io nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(test_register_cli PRIVATE HELIXSCAN_BIN="$<TARGET_FILE:helixscan>")
add_dependencies(test_register_cli helixscan)
