target_sources(tvsolve_robots PRIVATE
  serial_chain.cpp
  kinematics.cpp
  puma560.cpp
  panda.cpp
  redundant5.cpp)
