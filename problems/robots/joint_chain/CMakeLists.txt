target_sources(tvsolve_robots PRIVATE joint_chain.cpp kinematics.cpp)
