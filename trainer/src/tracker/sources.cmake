# The tracker's training side (docs/tracker.md): body parts, the depth camera, training data
# (synthetic renders, real depth labelled from its reference skeleton), the forest, the
# tracker file's export and its check against the runtime, evaluation against references.
target_sources(puppet_trainer PRIVATE
  src/tracker/body_parts.cpp
  src/tracker/labelled_frame.cpp
  src/tracker/real/msr_frames.cpp
  src/tracker/forest/parallel.cpp
  src/tracker/forest/training_set.cpp
  src/tracker/forest/forest.cpp
  src/tracker/forest/leaf_votes.cpp
  src/tracker/forest/tree_builder.cpp
  src/tracker/forest/joint_modes.cpp
  src/tracker/forest/forest_predict.cpp
  src/tracker/export/export_forest.cpp
  src/tracker/export/check_export.cpp
  src/tracker/training/fit_tracker.cpp
  src/tracker/eval/tracker_eval.cpp
  src/tracker/eval/eval_picture.cpp
)
# The tracker file's one writer and the defaults the trainer and the runtime's tests start
# from (src/tracker/export/). A library of its own, so that the runtime's tracker tests link
# it without the trainer's heavy dependencies; it fills the runtime's records
# (runtime/src/tracker/tracker_format.h), private to the runtime's tree, hence that path.
# It calls the runtime but does not link it: puppet_trainer links the library, and the tests
# link the runtime's sources compiled under their sanitizers (cmake/PuppetRuntimeChecked.cmake),
# which a second, uninstrumented copy on the link line could displace.
add_library(puppet_tracker_file STATIC
  src/tracker/export/tracker_file.cpp
  src/tracker/export/tracker_defaults.cpp
)
target_include_directories(puppet_tracker_file PUBLIC src ${PROJECT_SOURCE_DIR}/runtime/include
                                                      ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(puppet_tracker_file PUBLIC puppet_formats PRIVATE puppet_desktop_options)
target_link_libraries(puppet_trainer PRIVATE puppet_tracker_file)
# Synthetic depth (docs/tracker/synthetic.md): bodies, poses, the Kinect v1 sensor model,
# training frames and scenes, the calibration against real depth; pictures of frames.
target_sources(puppet_trainer PRIVATE
  src/tracker/synthetic/body_shape.cpp
  src/tracker/synthetic/volume.cpp
  src/tracker/synthetic/body_volumes.cpp
  src/tracker/synthetic/ray_cast.cpp
  src/tracker/synthetic/kinect_depth.cpp
  src/tracker/synthetic/posing.cpp
  src/tracker/synthetic/pose_sampler.cpp
  src/tracker/synthetic/pose_set.cpp
  src/tracker/synthetic/person_render.cpp
  src/tracker/synthetic/training_frames.cpp
  src/tracker/synthetic/calibration.cpp
  src/tracker/synthetic/scene.cpp
  src/tracker/picture/frame_picture.cpp
)
# The sample's performers pose synthetic bodies.
target_link_libraries(puppet_trainer PRIVATE puppet_sample_performer)
