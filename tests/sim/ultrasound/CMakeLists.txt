bifurc_add_test(ultrasound_config_test ultrasound_config_test.cc bifurc::sim)
bifurc_add_test(analytic_scene_test analytic_scene_test.cc bifurc::sim)
bifurc_add_test(bmode_simulator_test bmode_simulator_test.cc bifurc::sim opencv_imgproc)
