// The tree's tests use the installed checks (tvsolve/testing/fd_check_catch2.hpp) under their
// old names: tvsolve_test::normal_state, derivative_errors, directional_error, TVSOLVE_FD_CHECK.
#pragma once

#include "tvsolve/testing/fd_check_catch2.hpp"

namespace tvsolve_test {

using tvsolve::testing::DerivativeErrors;
using tvsolve::testing::derivative_errors;
using tvsolve::testing::directional_error;
using tvsolve::testing::normal_state;

}  // namespace tvsolve_test
