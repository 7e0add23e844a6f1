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

# The 1 kHz control loop on the UR5 (docs/robots.md, "Real-time loop"): needs the URDF layer.
# CTest runs it for 2 s; its tick is the one tests/test_allocations.cpp counts.
if(TARGET tvsolve_urdf)
  add_executable(example_realtime_loop realtime_loop.cpp)
  target_link_libraries(example_realtime_loop PRIVATE tvsolve tvsolve_warnings)
  if(TVSOLVE_BUILD_TESTS)
    add_test(NAME example_realtime_loop
             COMMAND example_realtime_loop --urdf ${PROJECT_SOURCE_DIR}/models/ur5.urdf
                     --seconds 2)
    set_tests_properties(example_realtime_loop PROPERTIES
      PASS_REGULAR_EXPRESSION "compute per tick +p50 +[0-9.]+ us +p99 +[0-9.]+ us +max +[0-9.]+ us"
      TIMEOUT 60)
  endif()
endif()
