tvsolve_layer(tvsolve_report report)
target_link_libraries(tvsolve_report PUBLIC tvsolve_core)
target_sources(tvsolve_report PRIVATE
  csv_trace.cpp figure.cpp files.cpp gnuplot.cpp interrupts.cpp json.cpp machine.cpp
  cli_help.cpp output_file.cpp output_plan.cpp plugin_list.cpp progress_bar.cpp run_figure.cpp run_job.cpp
  summary_json.cpp report.cpp)

