# The Device interface (header only) and its drivers, each a target of its own folder.
add_library(helix_device INTERFACE)
target_include_directories(helix_device INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(helix_device INTERFACE helix_core)

# hsif/: the library layer (appendix C) shared by every driver; sim/scene/ before sim/; drivers/
# (the catalog that links them all) last.
foreach(driver hsif sim/scene sim replay sick drivers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${driver}/CMakeLists.txt)
    add_subdirectory(${driver})
  endif()
endforeach()
