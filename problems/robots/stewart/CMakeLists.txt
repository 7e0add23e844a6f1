target_sources(tvsolve_robots PRIVATE
  platform.cpp
  forward_kinematics.cpp
  held_orientation.cpp
  leg_length_solver.cpp
  tracking.cpp)
