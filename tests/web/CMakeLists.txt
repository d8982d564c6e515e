# The server in-process on an ephemeral port, driven with httplib::Client (docs/api.md).
helix_test(test_web_security SOURCES test_web_security.cpp LIBS helix_web)
helix_test(test_web_geometry SOURCES test_web_geometry.cpp LIBS helix_web)
helix_test(test_web_acquire SOURCES test_web_acquire.cpp LIBS helix_web)
helix_test(test_web_process SOURCES test_web_process.cpp LIBS helix_web)
