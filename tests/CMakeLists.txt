# One GoogleTest executable per test file (small_gicp style), discovered into ctest.
set(HELIX_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/real" CACHE PATH
    "Folder of the real-sensor scans (../shared/data/real)")

function(helix_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HELIX_SHARED_DATA_DIR="${HELIX_SHARED_DATA_DIR}")
  helix_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300)
endfunction()

# Test folders mirror src/ layers; each has its own CMakeLists.txt of helix_test() lines.
foreach(layer core io device acquire process web cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
