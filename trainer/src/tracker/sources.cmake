# The tracker's training side (docs/tracker.md): body parts, the depth camera, training data
# (synthetic renders, real depth labelled from its reference skeleton), the forest, the
# tracker file's export and its check against the runtime, evaluation against references.
target_sources(puppet_trainer PRIVATE
  src/tracker/body_parts.cpp
  src/tracker/real/msr_frames.cpp
)
