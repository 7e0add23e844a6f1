target_sources(tvsolve_robots PRIVATE
  timing.cpp
  curve_path.cpp
  circle.cpp
  tricuspid.cpp
  four_leaf_clover.cpp
  butterfly.cpp
  cylinder.cpp)
