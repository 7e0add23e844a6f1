target_sources(tvsolve_robots PRIVATE so3.cpp chain_tracking.cpp sampled_path.cpp joint_limits.cpp)
