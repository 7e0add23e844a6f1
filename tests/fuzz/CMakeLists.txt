# libFuzzer targets (TVSOLVE_FUZZ=ON, clang): each takes arbitrary bytes and
# must never crash, hang, leak, trip ASan/UBSan or break its stated property.
# Seed corpora: tests/fuzz/<target>/. Run them with scripts/fuzz.sh.
foreach(target fuzz_disturbance_spec fuzz_config fuzz_backends fuzz_stepper fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE tvsolve_builtin tvsolve_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The one text of a figure that reaches gnuplot, and the escaping of error lines (report layer).
add_executable(fuzz_gnuplot_string fuzz_gnuplot_string.cpp)
target_include_directories(fuzz_gnuplot_string PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# tvsolve_builtin: fuzz_support.hpp starts every backend (PETSc) once before the first input.
target_link_libraries(fuzz_gnuplot_string PRIVATE tvsolve_report tvsolve_builtin tvsolve_warnings)
target_link_options(fuzz_gnuplot_string PRIVATE -fsanitize=fuzzer)
# The TOML experiment-file parser, when the optional layer is built (toml++ found).
if(TARGET tvsolve_experiment_file)
  add_executable(fuzz_experiment_file fuzz_experiment_file.cpp)
  target_include_directories(fuzz_experiment_file PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_experiment_file PRIVATE tvsolve_builtin tvsolve_experiment_file
                                                     tvsolve_warnings)
  target_link_options(fuzz_experiment_file PRIVATE -fsanitize=fuzzer)
endif()
