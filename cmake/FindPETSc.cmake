# PETSc through its pkg-config file (Debian's libpetsc-real-dev ships no CMake config):
# defines PETSc::PETSc. Installed beside tvsolve's package config, so that a consumer of
# a static tvsolve::petsc finds the same target (cmake/install.cmake).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(_tvsolve_petsc QUIET IMPORTED_TARGET PETSc)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(PETSc
  REQUIRED_VARS _tvsolve_petsc_LINK_LIBRARIES VERSION_VAR _tvsolve_petsc_VERSION)
if(PETSc_FOUND AND NOT TARGET PETSc::PETSc)
  add_library(PETSc::PETSc INTERFACE IMPORTED)
  set_target_properties(PETSc::PETSc PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::_tvsolve_petsc)
endif()
