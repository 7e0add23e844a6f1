# Checks bench_sparse's small report (ctest bench_sparse_small_report): the sections of
# issue 22 are there, and every warm run (analysis from the cache) matched its cold run.
file(READ "${REPORT}" text)
foreach(section "## The bandwidth floor (issue 22)" "GB/s" "per sample / floor"
                "## The first sample, and reuse across runs (issue 22)" "| cg |")
  string(FIND "${text}" "${section}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${REPORT} lacks '${section}'")
  endif()
endforeach()
string(FIND "${text}" "| **no** |" differs)
if(NOT differs EQUAL -1)
  message(FATAL_ERROR "${REPORT}: a warm run's x differs from its cold run's")
endif()
string(FIND "${text}" "failed:" failed)
if(NOT failed EQUAL -1)
  message(FATAL_ERROR "${REPORT}: a case failed")
endif()
