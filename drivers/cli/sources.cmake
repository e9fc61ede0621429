# target_sources(puppet-run PRIVATE ...)
target_sources(puppet-run PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/kinect_command.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kinect_session.cpp
)
