helix_test(test_preprocess SOURCES test_preprocess.cpp LIBS helix_process)
helix_test(test_slow_angle_trig SOURCES test_slow_angle_trig.cpp LIBS helix_process)
helix_test(test_report SOURCES test_report.cpp LIBS helix_process)
helix_test(test_resolution SOURCES test_resolution.cpp LIBS helix_process)
helix_test(test_noise SOURCES test_noise.cpp LIBS helix_process)
helix_test(test_noise_truth SOURCES test_noise_truth.cpp ${PROJECT_SOURCE_DIR}/bench/noise_truth.cpp
           LIBS helix_process helix_sim)
target_include_directories(test_noise_truth PRIVATE ${PROJECT_SOURCE_DIR}/bench)
