target_sources(tvsolve PRIVATE
  serial_chain.cpp
  kinematics.cpp
  puma560.cpp
  panda.cpp
  redundant5.cpp)
