# Programs that use the library as a user would. Each is built with the project
# and run by CTest, so that the code the README and docs show keeps compiling
# and keeps working.
foreach(example library experiments)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE tvsolve tvsolve_warnings)
  if(TVSOLVE_BUILD_TESTS)
    add_test(NAME example_${example} COMMAND example_${example})
  endif()
endforeach()

# "Write your equation, pick a stepper, run" (docs/autodiff.md): needs the Ceres layer.
if(TARGET tvsolve_ceres)
  add_executable(example_autodiff autodiff.cpp)
  target_link_libraries(example_autodiff PRIVATE tvsolve tvsolve_warnings)
  if(TVSOLVE_BUILD_TESTS)
    add_test(NAME example_autodiff COMMAND example_autodiff)
  endif()
endif()
