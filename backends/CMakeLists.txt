tvsolve_layer(tvsolve_dense dense)
target_link_libraries(tvsolve_dense PUBLIC tvsolve_core)
add_subdirectory(dense)
