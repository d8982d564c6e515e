# The virtual rig's world and optics: scenes, Embree ray casting, the AccuRange sensor model,
# ground truth. The built-in scenes (scenes/*.json) are embedded by a generated source.
set(HELIX_BUILTIN_SCENES
  flat-board
  board-tilted-back-45
  board-tilted-front-45
  board-tilted-right-45
  cylinder
  boards-45
  boards-60
  boards-90
  two-objects
  corridor
  big-board-5m
  big-board-7.5m
  big-board-8m
  big-board-8.5m
  big-board-9m
  big-board-10m
)
set(scene_files "")
foreach(name IN LISTS HELIX_BUILTIN_SCENES)
  list(APPEND scene_files "${PROJECT_SOURCE_DIR}/scenes/${name}.json")
endforeach()
set(embedded "${CMAKE_CURRENT_BINARY_DIR}/builtin_scenes_data.cpp")
list(JOIN scene_files "|" scene_files_arg)  # a ;-list would split the command line
add_custom_command(
  OUTPUT "${embedded}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${embedded}" "-DINPUTS=${scene_files_arg}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake"
  DEPENDS ${scene_files} "${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake"
  COMMENT "Embedding the built-in scenes"
  VERBATIM)

helix_library(scene
  SOURCES
    scene.cpp
    json_reader.cpp
    pose.cpp
    rig_pose.cpp
    mesh_file.cpp
    scene_file.cpp
    builtin_scenes.cpp
    "${embedded}"
    intersect.cpp
    raycaster.cpp
    optics_params.cpp
    optics.cpp
    truth.cpp
    truth_file.cpp
  PUBLIC_DEPS helix_core helix_device Eigen3::Eigen
  PRIVATE_DEPS embree helix_io ZLIB::ZLIB
)
# Two unity batches: the files parse the same Eigen, JSON and scene headers and compile the same
# template instances, twice instead of once per file.
# raycaster.cpp stays apart: in a batch it is an included file, and g++ reports its Impl (with a
# member of an anonymous-namespace type) as a header type of internal linkage (-Wsubobject-linkage).
set_target_properties(helix_scene PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
set_source_files_properties(raycaster.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
