# The page's assets that `helixscan serve` serves (HELIX_WEB_DIR = web/dist, src/web/CMakeLists.txt):
# web/scripts/build.mjs copies web/src and the npm modules pinned by package-lock.json (three.js,
# its OrbitControls addon, uPlot) there. No bundler; `npm ci` in web/ (scripts/install-deps.sh)
# must have run first, or the step fails saying so.
find_program(HELIX_NODE node)
if(NOT HELIX_NODE)
  message(WARNING "node not found: web/dist (the page of `helixscan serve`) is not built; run scripts/install-deps.sh")
  return()
endif()
file(GLOB_RECURSE HELIX_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/dist.stamp
  COMMAND ${HELIX_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/build.mjs ${CMAKE_CURRENT_SOURCE_DIR}/dist
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/dist.stamp
  DEPENDS ${HELIX_WEB_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/build.mjs
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "web: the page, three.js and uPlot into web/dist"
  VERBATIM)
add_custom_target(helix_web_dist ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/dist.stamp)
