# tests for pipeline/segmentation/ (the backends)
bifurc_add_test(segmentation_test segmentation_test.cc bifurc::pipeline opencv_imgproc)
bifurc_add_test(learned_model_test learned_model_test.cc bifurc::pipeline)
bifurc_add_test(backends_test backends_test.cc bifurc::pipeline opencv_imgproc)
