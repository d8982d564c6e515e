# Precompiled headers, shared: one PCH is built per group and every target of the group reuses it
# (REUSE_FROM), so the heavy third-party headers are parsed once per build, not once per file.
# A reuser must be compiled with the same flags as the PCH; macros it adds (HELIXSCAN_BIN, ...) are
# fine, a macro of the PCH that a reuser lacks is not, so the PCH targets carry no definitions.
#
#   HELIX_PCH_TESTS  every test executable (gtest, nlohmann/json, Eigen and the usual std headers).
# The libraries have none: src/ files are compiled exactly as written (a force-included <iomanip>
# makes std::quoted an ADL candidate next to helix::io's quoted() in src/io/cloud/ply_header.cpp).
option(HELIX_PCH_TESTS "Test executables share one precompiled header" ON)

set(HELIX_PCH_STD_HEADERS
  <algorithm> <array> <chrono> <cmath> <cstdint> <cstring> <filesystem> <fstream> <functional>
  <limits> <map> <memory> <mutex> <numbers> <optional> <random> <set> <span> <sstream> <string>
  <string_view> <thread> <utility> <vector>)

# helix_pch_target(name HEADERS ... LIBS ...): an object library that only builds the PCH.
function(helix_pch_target name)
  cmake_parse_arguments(ARG "" "" "HEADERS;LIBS;OPTIONS" ${ARGN})
  set(stub ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  if(NOT EXISTS ${stub})
    file(WRITE ${stub} "// Builds the shared precompiled header of ${name} (cmake/HelixPch.cmake).\n")
  endif()
  add_library(${name} OBJECT ${stub})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${ARG_OPTIONS})
  target_precompile_headers(${name} PRIVATE ${ARG_HEADERS})
  helix_target_warnings(${name})
endfunction()
