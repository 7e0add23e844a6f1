// Table I's Ceres row, the solve-to-convergence baseline (issue 9,
// docs/ceres.md): its claims — where solving each sample wins and where it
// loses — and its section of the report. Both are empty without the row.
#pragma once

#include "tvsolve/experiments/table1.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments::table1 {

std::vector<Claim> assess_baseline(const Table1Results& results);
std::string baseline_section(const Table1Results& results, const std::vector<Claim>& claims);

// "t ∈ [1, 4)".
std::string window_text(const Window& window);

}  // namespace tvsolve::experiments::table1
