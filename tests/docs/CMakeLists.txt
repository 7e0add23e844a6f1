# The documentation's code blocks, checked by tests/docs/check_docs.py: one test per page
# (label `docs`, `ctest -L docs`), and the checker's own check that it reports each broken
# block of tests/docs/broken.md. The marker vocabulary: docs/reliability.md, "Documentation
# that is tested". Added after python/, whose interpreter runs the pages' Python blocks.
if(NOT TARGET tvsolve_python)
  message(WARNING "tvsolve: no Python module: the docs tests (ctest -L docs) are not added")
  return()
endif()
file(GLOB pages CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/docs/*.md)
set(checker "${Python3_EXECUTABLE}" ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py
            --root ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR})
foreach(page README.md ${pages})
  add_test(NAME "docs: ${page}" COMMAND ${checker} ${page})
  set_tests_properties("docs: ${page}" PROPERTIES LABELS docs)
endforeach()
add_test(NAME "docs: the checker reports each broken block" COMMAND ${checker} --self-test)
set_tests_properties("docs: the checker reports each broken block" PROPERTIES LABELS docs)
