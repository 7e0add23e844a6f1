target_sources(tvsolve_cli PRIVATE
  main.cpp
  batch_command.cpp
  run_flags.cpp
  list_command.cpp
  panda_clover_command.cpp
  puma560_command.cpp
  reproduce_tracking.cpp
  plugin_flags.cpp
  run_command.cpp
  serial_butterfly_command.cpp
  stewart_command.cpp
  study_noise.cpp
  study_order.cpp
  study_report.cpp
  table1_command.cpp)
