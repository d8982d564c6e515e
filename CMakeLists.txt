cmake_minimum_required(VERSION 3.25)
project(helixscan VERSION 0.1.0 LANGUAGES CXX)

# The build type is the user's (presets set it); never forced here.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HELIX_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(HELIX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HELIX_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(HELIX_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(HELIX_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HelixWarnings)

find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(liblzf REQUIRED)  # PCD binary_compressed (Debian liblzf-dev)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)

if(HELIX_BUILD_FUZZ)
  # Instrument every library for coverage and ASan; fuzz/ links the fuzzer runtime per target.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HELIX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(HelixPch)  # after the sanitizer flags: a shared PCH is built with the flags of its users

# Lower layers first; a layer never includes a higher one (see docs/architecture.md).
foreach(layer core io device acquire process app web cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/CMakeLists.txt)
    add_subdirectory(src/${layer})
  endif()
endforeach()

add_subdirectory(tools)
add_subdirectory(web)  # the page's assets (web/dist) for `helixscan serve`

if(HELIX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(HELIX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(HELIX_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
