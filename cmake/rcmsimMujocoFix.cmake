# Debian 12's mujoco::mujoco lists /usr/include/libqhull_r/, which libmujoco-dev does not
# install, and CMake refuses targets with missing include directories: drop the missing ones.
get_target_property(_rcmsim_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(_rcmsim_mj_inc)
  set(_rcmsim_mj_ok "")
  foreach(_d IN LISTS _rcmsim_mj_inc)
    if(EXISTS "${_d}")
      list(APPEND _rcmsim_mj_ok "${_d}")
    endif()
  endforeach()
  set_property(TARGET mujoco::mujoco PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_rcmsim_mj_ok}")
endif()
