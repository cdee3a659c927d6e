# tests for pipeline/diagnosis/ (why a run failed, on constructed cases)
bifurc_add_test(diagnosis_test diagnosis_test.cc bifurc::pipeline bifurc::sim opencv_imgproc)
