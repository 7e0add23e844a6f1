// The assess step's vocabulary: a claim of a seed paper, what we measure, and
// a verdict decided from those numbers with a stated tolerance — never typed.
// A reproduction's assess function returns its claims; its render step prints
// them (status_line, claims_table) and the golden tests pin their verdicts and
// numbers.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace tvsolve::experiments {

// Claim::source of the claims about the `ceres` baseline (experiments/baseline.hpp).
inline const char* const kBaselineSource = "baseline";

enum class Verdict { Confirmed, Partly, NotConfirmed };
// "confirmed", "partly", "not confirmed".
const char* to_string(Verdict verdict);

struct Claim {
  std::string key;    // short and stable, e.g. "mni-order": what tests look a claim up by
  std::string paper;  // the claim, cited
  std::string ours;   // our numbers, as text
  Verdict verdict = Verdict::NotConfirmed;
  std::string why;  // the reason, when not confirmed (or what qualifies a confirmation)
  std::map<std::string, double> numbers;  // the numbers the verdict was decided on, by name
  // Whose claim it is: empty for the paper's; kBaselineSource for what
  // docs/ceres.md says of the solve-to-convergence row beside the paper's rules.
  std::string source;
  // Throws std::out_of_range naming the claim and the number.
  double number(const std::string& name) const;
};

// The claim with `key`; throws std::out_of_range naming the known keys.
const Claim& find_claim(const std::vector<Claim>& claims, const std::string& key);

// "confirmed: the paper's claim", one line a claim, for the console.
std::string verdict_lines(const std::vector<Claim>& claims);
// "2 of 4 claims confirmed, 1 partly, 1 not confirmed".
std::string verdict_counts(const std::vector<Claim>& claims);
// "**Status:** 2 of 4 claims confirmed, 1 partly, 1 not confirmed."
std::string status_line(const std::vector<Claim>& claims);
// A Markdown table of the claims: the paper says | we measure | verdict | why
// (`said` names the first column).
std::string claims_table(const std::vector<Claim>& claims,
                         const std::string& said = "the paper says");
// The claims whose source is `source` ("": the paper's), in their order.
std::vector<Claim> claims_of(const std::vector<Claim>& claims, const std::string& source);

// What the numbers of a claim are compared with.
// |a/b − 1| ≤ tolerance.
bool agrees(double a, double b, double tolerance);
// The decade of v, ⌊log10 v⌋ (−3 for 2.1e-3); a very negative number for v ≤ 0 or NaN.
int decade(double v);
// The order p of a power law y = c·x^p through two points (x1, y1), (x2, y2).
double measured_order(double x1, double y1, double x2, double y2);
// "agreed within 10 %" when |ours/paper − 1| ≤ tolerance, else "the paper's is 9.95 times ours"
// (or "ours is 3.1 times the paper's").
std::string comparison_text(double ours, double paper, double tolerance);
// v as the papers write it: "3.0·10⁻³" (`digits` significant digits), "10⁻⁴" for an exact power.
std::string power_text(double v, int digits = 2);
// v with `digits` significant digits, as a stream writes it by default (0.25, 1e-05).
std::string number_text(double v, int digits = 6);
// v rounded to `digits` significant digits, never in exponent form: 1700, 0.09, 3.5.
std::string significant(double v, int digits = 2);
// "a, b and c"; "" for none.
std::string list_text(const std::vector<std::string>& items);

}  // namespace tvsolve::experiments
