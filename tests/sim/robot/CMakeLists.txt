# tests for sim/robot/ (the MuJoCo UR3e scan). The scene test opens the model through MuJoCo
# directly; the render test is the only one linking bifurc::sim_render (OSMesa).
include(${PROJECT_SOURCE_DIR}/sim/robot/mujoco_target.cmake)
bifurc_add_test(ur3e_kinematics_test ur3e_kinematics_test.cc bifurc::sim)
bifurc_add_test(scan_scene_test scan_scene_test.cc bifurc::sim mujoco::mujoco)
bifurc_add_test(robot_config_test robot_config_test.cc bifurc::sim bifurc::scenario)
bifurc_add_test(scan_simulator_test scan_simulator_test.cc bifurc::sim)
bifurc_add_test(insertion_reach_test insertion_reach_test.cc bifurc::sim)
if(TARGET bifurc_sim_render)
  bifurc_add_test(scan_renderer_test scan_renderer_test.cc bifurc::sim_render opencv_imgproc)
endif()
