# Problem plugins. tvsolve_problems: the linear systems of the seeds and the
# property tests; tvsolve_sparse_problems: grid-linear and bratu;
# tvsolve_robots: serial arms, paths and the Stewart platform.
tvsolve_layer(tvsolve_problems problems)
target_link_libraries(tvsolve_problems PUBLIC tvsolve_core)
add_subdirectory(matrix_sqrt)
add_subdirectory(paper_linear)
add_subdirectory(qp)
add_subdirectory(random_smooth)
add_subdirectory(rotation2x2)
add_subdirectory(matrix_equations)  # issue 20: matrix-inverse, pseudo-inverse, sylvester, lyapunov
target_sources(tvsolve_problems PRIVATE register.cpp)

# The large sparse families, assembled in parallel.
tvsolve_layer(tvsolve_sparse_problems sparse_problems)
target_link_libraries(tvsolve_sparse_problems PUBLIC tvsolve_core)
tvsolve_use_openmp(tvsolve_sparse_problems)
add_subdirectory(sparse)

tvsolve_layer(tvsolve_robots robots)
# The dense COD is the default backend of the platform's inner solve.
target_link_libraries(tvsolve_robots PUBLIC tvsolve_core PRIVATE tvsolve_dense)
add_subdirectory(robots)
if(TVSOLVE_HAVE_URDF)
  add_subdirectory(urdf)           # tvsolve_urdf (optional): URDF models, urdf-tracking
endif()
