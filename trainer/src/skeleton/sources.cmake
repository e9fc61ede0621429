target_sources(puppet_trainer PRIVATE src/skeleton/forward_kinematics.cpp)
target_sources(puppet_trainer PRIVATE src/skeleton/user_frames_from_motion.cpp)
