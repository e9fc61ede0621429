# The C API and an instance's life: workspace layout, model summary, the per-frame
# orchestration of the jobs (step.cpp).
target_sources(puppet_runtime_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/status_messages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/user_input.cpp
  ${CMAKE_CURRENT_LIST_DIR}/workspace_layout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/model_info.cpp
  ${CMAKE_CURRENT_LIST_DIR}/clip_clock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/driver_joints.cpp
  ${CMAKE_CURRENT_LIST_DIR}/user_drive.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compose_pose.cpp
  ${CMAKE_CURRENT_LIST_DIR}/step.cpp
  ${CMAKE_CURRENT_LIST_DIR}/instance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/api.cpp
)
