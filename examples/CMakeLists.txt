# Example programs: built with the library and run by CTest, so that CI runs them.

# "Write your equation, pick a stepper, run" (docs/autodiff.md): needs the Ceres layer.
if(TARGET tvsolve_ceres)
  add_executable(example_autodiff autodiff.cpp)
  target_link_libraries(example_autodiff PRIVATE tvsolve tvsolve_warnings)
  if(TVSOLVE_BUILD_TESTS)
    add_test(NAME "example: autodiff" COMMAND example_autodiff)
  endif()
endif()
