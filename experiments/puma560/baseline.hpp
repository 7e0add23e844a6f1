// PUMA 560's Ceres row, the solve-to-convergence baseline (issue 9,
// docs/ceres.md): its claims — where solving each sample wins and where it
// loses — and its section of the report. Both are empty without the row.
#pragma once

#include "tvsolve/experiments/puma560.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments::puma560 {

std::vector<Claim> assess_baseline(const Puma560Results& results);
std::string baseline_section(const Puma560Results& results, const std::vector<Claim>& claims);

}  // namespace tvsolve::experiments::puma560
