target_sources(puppet_trainer PRIVATE src/skeleton/forward_kinematics.cpp)
