# The tracker's training side (docs/tracker.md): body parts, the depth camera, training data
# (synthetic renders, real depth labelled from its reference skeleton), the forest, the
# tracker file's export and its check against the runtime, evaluation against references.
target_sources(puppet_trainer PRIVATE
  src/tracker/body_parts.cpp
  src/tracker/real/msr_frames.cpp
)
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
# The sample's performers pose synthetic bodies; frames render on several threads.
find_package(Threads REQUIRED)
target_link_libraries(puppet_trainer PRIVATE puppet_sample_performer PUBLIC Threads::Threads)
