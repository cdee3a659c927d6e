# bifurc::sim — sweep sources: analytic tube sweeps (tests, demo), the MuJoCo UR3e scan
# (sim/robot/) and the B-mode synthesizer (sim/ultrasound/). GL-free: OSMesa rendering lives in
# the separate target bifurc::sim_render (sim/robot/), which only the CLI links.
add_library(bifurc_sim
  analytic_tubes.cc
)
add_library(bifurc::sim ALIAS bifurc_sim)
target_include_directories(bifurc_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_sim PUBLIC bifurc::core bifurc::calibration PRIVATE opencv_imgproc)

# Each area adds its sources to bifurc_sim with target_sources() in its own CMakeLists.
foreach(area robot ultrasound calibration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
