# tests for pipeline/core/ (checks, strict YAML/JSON, poses, image files, recorded sweeps)
bifurc_add_test(yaml_archive_test yaml_archive_test.cc bifurc::pipeline)
bifurc_add_test(image_io_test image_io_test.cc bifurc::pipeline opencv_imgcodecs PNG::PNG)
bifurc_add_test(recorded_sweep_test recorded_sweep_test.cc bifurc::pipeline bifurc::sim opencv_imgcodecs)
