// What `tvsolve tune` shows of a result (docs/tuning.md): the text of the search, every
// evaluated point as CSV, and the objective along the search as a figure.
#pragma once

#include "tvsolve/experiments/tune.hpp"

#include <string>
#include <vector>

namespace tvsolve {

// "theta = 0.25, eta = 0.5": six significant digits, for reading (the CSV and JSON keep all).
std::string tune_gains_text(const TuneResult& result, const std::vector<double>& values);
// The search, the start, the tuned gains and how much better they are, a line each.
std::string tune_report_text(const TuneResult& result);
// evaluation,objective,best,<gains>,failed: one row per evaluated point, every digit.
std::string tune_history_csv(const TuneResult& result);
// The objective at each point and the best so far, against the evaluation, into FILE.png.
void draw_tune_history(const TuneResult& result, const std::string& png);

}  // namespace tvsolve
