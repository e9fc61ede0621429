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
  src/tracker/forest/forest_predict.cpp
)
