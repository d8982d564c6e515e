# The server in-process on an ephemeral port, driven with httplib::Client (docs/api.md).
helix_test(test_web_security SOURCES test_web_security.cpp LIBS helix_web)
helix_test(test_web_geometry SOURCES test_web_geometry.cpp LIBS helix_web)
helix_test(test_web_acquire SOURCES test_web_acquire.cpp LIBS helix_web)
helix_test(test_web_process SOURCES test_web_process.cpp LIBS helix_web)
helix_test(test_web_static SOURCES test_web_static.cpp LIBS helix_web)

# Browser tests of the page (web/tests/*.test.mjs): node's test runner drives Debian's chromium
# headless through playwright-core against a real `helixscan serve`. scripts/install-deps.sh
# installs chromium, Node.js and the npm packages; a missing one fails the test, it is not skipped.
find_program(HELIX_NODE node)
if(NOT HELIX_NODE)
  set(HELIX_NODE node)
endif()
add_test(NAME web_ui
  COMMAND ${HELIX_NODE} --test --test-reporter=spec ${PROJECT_SOURCE_DIR}/web/tests/ui.test.mjs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
set_tests_properties(web_ui PROPERTIES
  ENVIRONMENT "HELIXSCAN_BIN=$<TARGET_FILE:helixscan>;HELIX_WEB_ARTIFACTS=${CMAKE_BINARY_DIR}/web-artifacts"
  TIMEOUT 400 RUN_SERIAL TRUE)
# The page's binary decoders and colour modes, in plain node (no browser, no server).
add_test(NAME web_page_decoders
  COMMAND ${HELIX_NODE} --test --test-reporter=spec ${PROJECT_SOURCE_DIR}/web/tests/geometry.test.mjs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
# The page as a person uses it (issue 18): load time, reload, errors, warm-up, lit view, scans.
add_test(NAME web_app
  COMMAND ${HELIX_NODE} --test --test-reporter=spec ${PROJECT_SOURCE_DIR}/web/tests/app.test.mjs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
set_tests_properties(web_app PROPERTIES
  ENVIRONMENT "HELIXSCAN_BIN=$<TARGET_FILE:helixscan>;HELIX_WEB_ARTIFACTS=${CMAKE_BINARY_DIR}/web-artifacts"
  TIMEOUT 600 RUN_SERIAL TRUE)
helix_test(test_server_options SOURCES test_server_options.cpp LIBS helix_web)
