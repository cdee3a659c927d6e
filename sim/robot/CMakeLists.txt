# The MuJoCo UR3e scan (docs/robot.md), part of bifurc::sim. MuJoCo stays private: the public
# headers here are plain structs and Eigen.
include(${PROJECT_SOURCE_DIR}/sim/robot/mujoco_target.cmake)
target_sources(bifurc_sim PRIVATE
  robot_config.cc
  ur3e_kinematics.cc
  scan_scene.cc
  scan_simulator.cc
  insertion_reach.cc
  internal/mujoco_support.cc
  internal/arm_control.cc
  internal/robot_sweep.cc
  internal/mujoco_lazy.cc
)
# MuJoCo's headers only: the library is dlopen'ed by its soname on first use
# (internal/mujoco_lazy.cc), so that it and its X11/GL dependencies do not load with every command.
bifurc_soname_of(mujoco::mujoco bifurc_mujoco_soname)
get_target_property(bifurc_mujoco_include mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(bifurc_sim PRIVATE ${bifurc_mujoco_include})
target_compile_definitions(bifurc_sim PRIVATE BIFURC_LIBMUJOCO_SONAME="${bifurc_mujoco_soname}")
target_link_libraries(bifurc_sim PRIVATE ${CMAKE_DL_LIBS})
bifurc_fuzz_coverage(TARGET bifurc_sim robot_config.cc)

# bifurc::sim_render — headless OSMesa rendering of a simulated scan. Only the CLI (and its own
# test) link it: never EGL or GLFW in the same binary (docs/robot.md, MuJoCo 2.2.2 GL loader).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scan_renderer.cc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(bifurc_sim_render scan_renderer.cc)
add_library(bifurc::sim_render ALIAS bifurc_sim_render)
target_include_directories(bifurc_sim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bifurc_sim_render
  PUBLIC bifurc::sim opencv_core
  PRIVATE mujoco::mujoco PkgConfig::OSMESA opencv_imgproc)
endif()
