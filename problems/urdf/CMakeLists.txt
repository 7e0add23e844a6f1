# tvsolve_urdf: URDF models through urdfdom, and the urdf-tracking problem (optional).
tvsolve_layer(tvsolve_urdf urdf)
# The guard tells builtin_plugins() and the tests that the layer is there.
target_link_libraries(tvsolve_urdf PUBLIC tvsolve_robots PRIVATE ${urdfdom_LIBRARIES})
target_include_directories(tvsolve_urdf SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(tvsolve_urdf PUBLIC TVSOLVE_HAVE_URDF)
target_sources(tvsolve_urdf PRIVATE urdf_chain.cpp register.cpp)
