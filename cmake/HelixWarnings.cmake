# Warnings are set per target, never globally, so third-party headers keep their own.
function(helix_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Wpedantic)
  if(HELIX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A helixscan library target: helix_<name>, sources relative to the folder, include root src/.
function(helix_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(helix_${name} STATIC ${ARG_SOURCES})
  target_include_directories(helix_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(helix_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  helix_target_warnings(helix_${name})
endfunction()
