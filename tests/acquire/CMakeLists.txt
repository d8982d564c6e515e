helix_test(test_device_spec SOURCES test_device_spec.cpp LIBS helix_acquire)
helix_test(test_planner SOURCES test_planner.cpp LIBS helix_acquire)
helix_test(test_measure SOURCES test_measure.cpp LIBS helix_acquire)
