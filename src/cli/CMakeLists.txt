target_sources(tvsolve_cli PRIVATE
  main.cpp
  batch_command.cpp
  list_command.cpp
  plugin_flags.cpp
  reproduce_command.cpp
  run_command.cpp
  run_flags.cpp
  run_outputs.cpp
  signals.cpp
  study_command.cpp
  tune_command.cpp
  version.cpp)
