# find_package(mujoco) with a fix for Debian's libmujoco-dev 2.2.2, whose mujoco::mujoco lists
# /usr/include/libqhull_r/ as an include directory although nothing installs it (CMake then
# refuses to generate). Include this file instead of calling find_package(mujoco) directly.
find_package(mujoco REQUIRED)
get_target_property(_bifurc_mujoco_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_bifurc_mujoco_inc_ok "")
foreach(_dir IN LISTS _bifurc_mujoco_inc)
  if(EXISTS "${_dir}")
    list(APPEND _bifurc_mujoco_inc_ok "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                      "${_bifurc_mujoco_inc_ok}")
