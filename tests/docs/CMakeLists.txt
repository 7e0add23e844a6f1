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
# The pages that run `cmake --install build` take turns: each install rewrites the build's
# install_manifest.txt.
set(installing README.md docs/library.md docs/python.md)
foreach(page README.md ${pages})
  add_test(NAME "docs: ${page}" COMMAND ${checker} ${page})
  set_tests_properties("docs: ${page}" PROPERTIES LABELS docs)
  if(page IN_LIST installing)
    set_tests_properties("docs: ${page}" PROPERTIES RESOURCE_LOCK tvsolve_docs_install)
  endif()
endforeach()
add_test(NAME "docs: the checker reports each broken block" COMMAND ${checker} --self-test)
set_tests_properties("docs: the checker reports each broken block" PROPERTIES LABELS docs)
