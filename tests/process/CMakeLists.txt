helix_test(test_preprocess SOURCES test_preprocess.cpp LIBS helix_process)
helix_test(test_slow_angle_trig SOURCES test_slow_angle_trig.cpp LIBS helix_process)
helix_test(test_report SOURCES test_report.cpp LIBS helix_process)
helix_test(test_pipeline SOURCES test_pipeline.cpp LIBS helix_process)
