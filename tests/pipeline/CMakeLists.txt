# tests for pipeline/ (one *_test.cc per header)
bifurc_test_executable(pipeline_tests)
add_subdirectory(core)
add_subdirectory(segmentation)
add_subdirectory(method)
add_subdirectory(scoring)
add_subdirectory(needle)

# the wire-phantom calibration estimator
add_subdirectory(calibration)
# the field's file formats
add_subdirectory(formats)
