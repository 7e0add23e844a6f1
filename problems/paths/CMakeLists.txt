target_sources(tvsolve PRIVATE
  timing.cpp
  curve_path.cpp
  tricuspid.cpp
  four_leaf_clover.cpp
  butterfly.cpp
  cylinder.cpp)
