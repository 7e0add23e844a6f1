# Test-only plugins (tests/test_plugins.cpp): MODULE libraries on tvsolve::plugin, as a user's
# would be, one per way a plugin is accepted or refused.
foreach(plugin kinds other_version other_layout clash)
  add_library(tvsolve_test_${plugin}_plugin MODULE ${plugin}_plugin.cpp)
  target_link_libraries(tvsolve_test_${plugin}_plugin PRIVATE tvsolve::plugin tvsolve_warnings)
endforeach()
add_library(tvsolve_test_not_a_plugin MODULE not_a_plugin.cpp)
target_link_libraries(tvsolve_test_not_a_plugin PRIVATE tvsolve_warnings)
