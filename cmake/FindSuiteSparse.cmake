# FindSuiteSparse: CHOLMOD, SPQR and what they link, for SuiteSparse 5.x, which
# ships no CMake package configuration (Debian's libsuitesparse-dev 5.12).
#
#   find_package(SuiteSparse [VERSION] [REQUIRED] COMPONENTS CHOLMOD SPQR)
#
# Components: SuiteSparse_config AMD CAMD COLAMD CCOLAMD CHOLMOD SPQR. Asking
# for CHOLMOD brings in the ordering libraries it depends on; SPQR brings in
# CHOLMOD. Each found component becomes an imported target SuiteSparse::NAME
# that carries its include directory and its dependencies.
#
# Sets SuiteSparse_FOUND, SuiteSparse_VERSION, SuiteSparse_INCLUDE_DIR and
# SuiteSparse_<C>_FOUND / SuiteSparse_<C>_LIBRARY for each component.
#
# The shared libraries already record their own dependencies (BLAS, LAPACK,
# METIS, OpenMP), so nothing more is linked here; a static SuiteSparse would
# need BLAS, LAPACK and METIS added by the caller.

include(FindPackageHandleStandardArgs)

find_path(SuiteSparse_INCLUDE_DIR NAMES SuiteSparse_config.h
          PATH_SUFFIXES suitesparse include/suitesparse)

if(SuiteSparse_INCLUDE_DIR AND EXISTS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h")
  file(STRINGS "${SuiteSparse_INCLUDE_DIR}/SuiteSparse_config.h" _ss_version_lines
       REGEX "^#define SUITESPARSE_(MAIN|SUB|SUBSUB)_VERSION[ \t]+[0-9]+")
  foreach(_part MAIN SUB SUBSUB)
    string(REGEX MATCH "SUITESPARSE_${_part}_VERSION[ \t]+([0-9]+)" _ignored "${_ss_version_lines}")
    set(_ss_${_part} "${CMAKE_MATCH_1}")
  endforeach()
  set(SuiteSparse_VERSION "${_ss_MAIN}.${_ss_SUB}.${_ss_SUBSUB}")
endif()

# Library file name and direct dependencies of each component.
set(_ss_lib_SuiteSparse_config suitesparseconfig)
set(_ss_lib_AMD amd)
set(_ss_lib_CAMD camd)
set(_ss_lib_COLAMD colamd)
set(_ss_lib_CCOLAMD ccolamd)
set(_ss_lib_CHOLMOD cholmod)
set(_ss_lib_SPQR spqr)
set(_ss_deps_AMD SuiteSparse_config)
set(_ss_deps_CAMD SuiteSparse_config)
set(_ss_deps_COLAMD SuiteSparse_config)
set(_ss_deps_CCOLAMD SuiteSparse_config)
set(_ss_deps_CHOLMOD AMD CAMD COLAMD CCOLAMD SuiteSparse_config)
set(_ss_deps_SPQR CHOLMOD SuiteSparse_config)

# The components asked for, with their dependencies, dependencies first.
set(_ss_wanted ${SuiteSparse_FIND_COMPONENTS})
if(NOT _ss_wanted)
  set(_ss_wanted CHOLMOD)
endif()
set(_ss_all)
foreach(_c IN LISTS _ss_wanted)
  if(NOT DEFINED _ss_lib_${_c})
    message(FATAL_ERROR "FindSuiteSparse: unknown component '${_c}' (known: SuiteSparse_config "
                        "AMD CAMD COLAMD CCOLAMD CHOLMOD SPQR)")
  endif()
  list(APPEND _ss_all ${_ss_deps_${_c}} ${_c})
endforeach()
foreach(_c IN LISTS _ss_all)
  list(APPEND _ss_all ${_ss_deps_${_c}})
endforeach()
set(_ss_order SuiteSparse_config AMD CAMD COLAMD CCOLAMD CHOLMOD SPQR)
set(_ss_components)
foreach(_c IN LISTS _ss_order)
  if(_c IN_LIST _ss_all)
    list(APPEND _ss_components ${_c})
  endif()
endforeach()

foreach(_c IN LISTS _ss_components)
  find_library(SuiteSparse_${_c}_LIBRARY NAMES ${_ss_lib_${_c}})
  mark_as_advanced(SuiteSparse_${_c}_LIBRARY)
  set(SuiteSparse_${_c}_FOUND FALSE)
  if(SuiteSparse_${_c}_LIBRARY AND SuiteSparse_INCLUDE_DIR)
    set(SuiteSparse_${_c}_FOUND TRUE)
    foreach(_d IN LISTS _ss_deps_${_c})
      if(NOT SuiteSparse_${_d}_FOUND)
        set(SuiteSparse_${_c}_FOUND FALSE)
      endif()
    endforeach()
  endif()
  if(SuiteSparse_${_c}_FOUND AND NOT TARGET SuiteSparse::${_c})
    add_library(SuiteSparse::${_c} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${_c} PROPERTIES
      IMPORTED_LOCATION "${SuiteSparse_${_c}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}")
    set(_ss_links)
    foreach(_d IN LISTS _ss_deps_${_c})
      list(APPEND _ss_links SuiteSparse::${_d})
    endforeach()
    if(_ss_links)
      set_target_properties(SuiteSparse::${_c} PROPERTIES INTERFACE_LINK_LIBRARIES "${_ss_links}")
    endif()
  endif()
endforeach()

mark_as_advanced(SuiteSparse_INCLUDE_DIR)
find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS SuiteSparse_INCLUDE_DIR
  VERSION_VAR SuiteSparse_VERSION
  HANDLE_COMPONENTS)
