# tests for sim/ (mirrors sim/robot and sim/ultrasound in subfolders)
bifurc_test_executable(sim_tests)
foreach(area robot ultrasound calibration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

bifurc_add_test(analytic_tubes_test analytic_tubes_test.cc bifurc::sim opencv_imgproc)
