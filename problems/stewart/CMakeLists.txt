target_sources(tvsolve PRIVATE
  platform.cpp
  forward_kinematics.cpp
  held_orientation.cpp
  leg_length_solver.cpp
  tracking.cpp)
