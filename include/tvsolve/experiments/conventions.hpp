// The conventions the seed papers leave open (docs/papers.md), as variants of a reproduction's
// options: each reproduction runs its paper's claims again under each variant and its report
// says, claim by claim, which variants change the verdict and under which the claim holds.
#pragma once

#include "tvsolve/experiments/claims.hpp"

#include <functional>
#include <string>
#include <vector>

namespace tvsolve::experiments {

// One way of reading an open convention, applied to a reproduction's options.
template <class Options>
struct ConventionVariant {
  std::string key;    // short and stable: "raw", "squared", "znn-eta-1", "window-1-10"
  std::string label;  // as the report's column heads it: "injection raw (ω)"
  // Changes `options` to the variant; false where the variant does not apply to them (no ZNN
  // row, say), and the variant is not run.
  std::function<bool(Options&)> apply;
};

// A claim's measured figure and verdict under one variant.
struct ConventionCell {
  std::string figure;  // the numbers the verdict was decided on, "largest 3.2e-03"
  Verdict verdict = Verdict::NotConfirmed;
};

struct ConventionRow {
  std::string key;    // the claim's key
  std::string paper;  // the claim, as the report's claims table gives it
  std::vector<ConventionCell> cells;  // [variant], the defaults' first
};

// The paper's claims (Claim::source empty) under the reproduction's defaults and each variant.
struct ConventionsTable {
  std::vector<std::string> keys;    // [variant]: "default" first, then the variants run
  std::vector<std::string> labels;  // [variant]
  std::vector<ConventionRow> rows;  // in the defaults' order of claims

  // The variants (indices > 0) under which some claim's verdict differs from the defaults'.
  std::vector<std::size_t> changing() const;
  // The keys of the variants, the defaults' included, under which row `row` is confirmed.
  std::vector<std::string> confirmed_under(std::size_t row) const;
  // The cell of the claim `claim` under the variant `variant`; throws std::out_of_range.
  const ConventionCell& cell(const std::string& claim, const std::string& variant) const;
};

// "largest 3.2e-03, order 1.99": a claim's numbers, three digits each.
std::string figure_text(const Claim& claim);

// The table of the paper's claims of `defaults` and of each variant's claims (found by key;
// a claim a variant's assessment did not make reads "not assessed", NotConfirmed).
ConventionsTable conventions_table(const std::string& default_label,
                                   const std::vector<Claim>& defaults,
                                   const std::vector<std::string>& keys,
                                   const std::vector<std::string>& labels,
                                   const std::vector<std::vector<Claim>>& variants);

// The report's section: a Markdown table, one row a claim, the defaults' column, one column per
// variant that changes a verdict, and the variants under which the claim is confirmed ("none").
std::string conventions_markdown(const ConventionsTable& table);

}  // namespace tvsolve::experiments
