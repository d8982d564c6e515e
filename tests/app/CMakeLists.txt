helix_test(test_report SOURCES test_report.cpp LIBS helix_app)
helix_test(test_scan_run SOURCES test_scan_run.cpp LIBS helix_app helix_io)
