// The zoo's CSV as the one source of its numbers: render writes it from the results, reads it
// back, and writes every number of the report (tables, orders, prose) and assess decides every
// verdict from what it read, so that the report cannot say what its CSV does not.
#pragma once

#include "tvsolve/experiments/zoo.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments::zoo {

inline constexpr double kOrder = 0.25;        // a fitted order p "is" q when |p − q| ≤ this
inline constexpr double kRejectRatio = 1.1;   // constant noise "rejected": MSSRE(c) ≤ this · MSSRE(0)
inline constexpr double kRejectFloor = 1e-9;  // … + this (round-off where MSSRE(0) is round-off)
inline constexpr double kFoldAgree = 0.01;    // the rules' fold λ "agree" within 1 %

struct Row {
  std::string part;  // "cell" (the Δ × noise grid) or "ladder" (the extra zero-noise Δ)
  std::string problem, label, stepper, noise, status;
  double dt = 0, mssre = 0, actpu = 0, end_t = 0, end_lambda = 0;
  long samples = 0;
};

struct Table {
  std::vector<Row> rows;
  // The cell row; throws std::out_of_range naming what is missing.
  const Row& cell(const std::string& problem, double dt, const std::string& label,
                  const std::string& noise) const;
  // The zero-noise rows of the cells and the ladder, by Δ descending.
  std::vector<Row> zero_noise(const std::string& problem, const std::string& label) const;
};

// The CSV of the results: one line per run, numbers to 10 significant digits.
std::string csv_of(const ZooResults& results);
// Reads csv_of's text back; throws std::invalid_argument on a line it cannot read.
Table read_csv(const std::string& csv);

// The least-squares slope of log MSSRE over log Δ, zero noise, over the runs that completed
// (bratu-classic: that stopped with `fold`, whose MSSRE is before it); NaN with fewer than 2.
double fitted_order(const Table& t, const std::string& problem, const std::string& label);
// The order between the two Δ of the cells, zero noise.
double two_step_order(const Table& t, const std::string& problem, const std::string& label,
                      double coarse, double fine);
// Whether the constant noise left the rule's MSSRE at its zero-noise value at Δ = dt.
bool rejects_constant(const Table& t, const std::string& problem, const std::string& label,
                      double dt);

// The theory's noise-free order of a rule by label (docs/theory.md §2–4), NaN for the baseline.
double theory_order(const std::string& label);
// Whether the theory says the rule rejects a constant disturbance (docs/theory.md §5).
bool theory_rejects(const std::string& label);

}  // namespace tvsolve::experiments::zoo
