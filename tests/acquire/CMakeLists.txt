helix_test(test_device_spec SOURCES test_device_spec.cpp LIBS helix_acquire)
