# One GoogleTest executable per test file (small_gicp style), discovered into ctest.
set(HELIX_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data/real" CACHE PATH
    "Folder of the real-sensor scans (../shared/data/real)")

# The test files themselves are built at a lower level than the code under test whenever the
# build type optimises (Release -O3, the asan preset's -O1): optimising the gtest macros and
# fixtures costs most of a test file's compile time and changes nothing that is tested. The code
# under test keeps the build type's level: the src/ libraries, and any non-test source a test
# compiles in (e.g. bench/noise_truth.cpp) gets that level back below.
# HELIX_TEST_OPT: -Og with GCC (Release) compiles as fast as -O0 with the shared PCH, and the
# inline functions a test file emits are optimised: the linker keeps the first copy of each, the
# test file's, for the libraries too (std::sort, Eigen kernels), so -O0 copies would slow the code
# under test. -O0 under the sanitizers (ASan and UBSan check -O0 code at least as thoroughly).
string(TOUPPER "${CMAKE_BUILD_TYPE}" HELIX_BUILD_TYPE_UPPER)
string(REGEX MATCHALL "(^| )-O[0-9sgz]*" HELIX_BUILD_TYPE_OPT "${CMAKE_CXX_FLAGS_${HELIX_BUILD_TYPE_UPPER}}")
list(POP_BACK HELIX_BUILD_TYPE_OPT HELIX_UNDER_TEST_OPT)  # the last -O wins, as on the command line
string(STRIP "${HELIX_UNDER_TEST_OPT}" HELIX_UNDER_TEST_OPT)
if(HELIX_UNDER_TEST_OPT AND NOT HELIX_UNDER_TEST_OPT STREQUAL "-O0")
  if(HELIX_SANITIZE)
    set(HELIX_TEST_OPT_DEFAULT -O0)
  else()
    set(HELIX_TEST_OPT_DEFAULT -Og)
  endif()
  set(HELIX_TEST_OPT ${HELIX_TEST_OPT_DEFAULT} CACHE STRING
      "Optimisation level of the test files (the code under test keeps the build type's)")
  set(HELIX_TEST_OPTIONS ${HELIX_TEST_OPT})
endif()
# HELIX_BUILD_FUZZ instruments every target for the fuzzers' coverage (CMakeLists.txt); the test
# files need none of it (the libraries and fuzz/ keep it). Without it a test file compiles 17 %
# faster, and its inline functions, which the libraries then call too, run without the
# per-comparison callbacks.
if(HELIX_BUILD_FUZZ)
  list(APPEND HELIX_TEST_OPTIONS -fno-sanitize=fuzzer-no-link)
endif()

# One PCH for every test executable (cmake/HelixPch.cmake): gtest, nlohmann/json and Eigen are
# parsed once per build instead of once per test file.
set(HELIX_TEST_HEADER_LIBS GTest::gtest nlohmann_json::nlohmann_json Eigen3::Eigen)
if(HELIX_PCH_TESTS)
  helix_pch_target(helix_test_pch
    HEADERS <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Core> ${HELIX_PCH_STD_HEADERS}
    LIBS ${HELIX_TEST_HEADER_LIBS}
    OPTIONS ${HELIX_TEST_OPTIONS})
endif()

set(HELIX_TEST_TMPDIR "${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY "${HELIX_TEST_TMPDIR}")

function(helix_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
    ${HELIX_TEST_HEADER_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    HELIX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HELIX_SHARED_DATA_DIR="${HELIX_SHARED_DATA_DIR}"
    # 1 under ASan + UBSan: a test may check a long claim on part of its input there, as long as
    # the Release run checks it at full size (say so at the test).
    HELIX_TEST_SANITIZED=$<BOOL:${HELIX_SANITIZE}>)
  target_compile_options(${name} PRIVATE ${HELIX_TEST_OPTIONS})
  if(HELIX_PCH_TESTS)
    target_precompile_headers(${name} REUSE_FROM helix_test_pch)
  endif()
  # A source from outside tests/ is code under test: the build type's flags, no test PCH.
  foreach(src IN LISTS ARG_SOURCES)
    if(IS_ABSOLUTE "${src}" AND NOT src MATCHES "^${PROJECT_SOURCE_DIR}/tests/")
      set_source_files_properties(${src} TARGET_DIRECTORY ${name} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
      if(HELIX_TEST_OPTIONS)
        set_source_files_properties(${src} TARGET_DIRECTORY ${name}
                                    PROPERTIES COMPILE_OPTIONS ${HELIX_UNDER_TEST_OPT})
      endif()
    endif()
  endforeach()
  helix_target_warnings(${name})
  # Temporary files under this build folder: two builds' suites on one machine (a clone's CI
  # beside a work tree) never share a temp file of the same name.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300
    ENVIRONMENT "TEST_TMPDIR=${HELIX_TEST_TMPDIR}"
    ENVIRONMENT_MODIFICATION "TMPDIR=set:${HELIX_TEST_TMPDIR}")
endfunction()

# Test folders mirror src/ layers; each has its own CMakeLists.txt of helix_test() lines.
foreach(layer core io device acquire process app web cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
