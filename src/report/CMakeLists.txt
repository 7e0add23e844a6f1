tvsolve_layer(tvsolve_report report)
target_link_libraries(tvsolve_report PUBLIC tvsolve_core)
target_sources(tvsolve_report PRIVATE
  csv_trace.cpp figure.cpp files.cpp gnuplot.cpp interrupts.cpp json.cpp machine.cpp
  output_file.cpp output_plan.cpp plugin_list.cpp progress_bar.cpp run_figure.cpp run_job.cpp
  summary_json.cpp report.cpp)
string(TOUPPER "${CMAKE_BUILD_TYPE}" TVSOLVE_BUILD_TYPE_UPPER)
set_source_files_properties(machine.cpp PROPERTIES COMPILE_DEFINITIONS
  "TVSOLVE_BUILD_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${TVSOLVE_BUILD_TYPE_UPPER}}\"")
