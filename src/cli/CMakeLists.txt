target_sources(tvsolve_cli PRIVATE
  main.cpp
  files.cpp
  gnuplot.cpp
  list_command.cpp
  run_command.cpp
  table1_command.cpp)
