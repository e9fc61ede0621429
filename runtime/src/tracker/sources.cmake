# The tracker (depth to skeleton, docs/runtime/tracker.md): its file read in place
# (tracker_format.h, open_tracker.h and the check_*.cpp it runs in order), one job per step
# of a frame, and the C API (puppet/tracker.h) with the workspace layout.
target_sources(puppet_runtime_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/tracker_sections.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_joints.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_trees.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_leaves.cpp
  ${CMAKE_CURRENT_LIST_DIR}/check_depth_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/open_tracker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/depth_input_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/floor_plane.cpp
  ${CMAKE_CURRENT_LIST_DIR}/foreground_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/person_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sample_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/forest_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mean_shift_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/skeleton_sides.cpp
  ${CMAKE_CURRENT_LIST_DIR}/skeleton_job.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker_layout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker_instance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker_info.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker_api.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker_step.cpp
)
