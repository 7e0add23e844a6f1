#include "tvsolve/experiments/claims.hpp"
#include "tvsolve/c_locale.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tvsolve::experiments {

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::Confirmed: return "confirmed";
    case Verdict::Partly: return "partly";
    case Verdict::NotConfirmed: return "not confirmed";
  }
  return "unknown";
}

double Claim::number(const std::string& name) const {
  const auto it = numbers.find(name);
  if (it == numbers.end())
    throw std::out_of_range("claim '" + key + "' has no number '" + name + "'");
  return it->second;
}

const Claim& find_claim(const std::vector<Claim>& claims, const std::string& key) {
  std::string known;
  for (const Claim& c : claims) {
    if (c.key == key) return c;
    known += (known.empty() ? "" : ", ") + c.key;
  }
  throw std::out_of_range("no claim '" + key + "' (known: " + known + ")");
}

std::string verdict_lines(const std::vector<Claim>& claims) {
  std::string out;
  for (const Claim& c : claims) out += std::string(to_string(c.verdict)) + ": " + c.paper + "\n";
  return out;
}

std::string verdict_counts(const std::vector<Claim>& claims) {
  int counts[3] = {0, 0, 0};
  for (const Claim& c : claims) ++counts[static_cast<int>(c.verdict)];
  TextStream line;
  line << counts[0] << " of " << claims.size() << " claims confirmed, " << counts[1]
       << " partly, " << counts[2] << " not confirmed";
  return line.str();
}

std::string status_line(const std::vector<Claim>& claims) {
  return "**Status:** " + verdict_counts(claims) + ".";
}

std::string claims_table(const std::vector<Claim>& claims, const std::string& said) {
  TextStream md;
  md << "| " << said << " | we measure | verdict | why |\n|---|---|---|---|\n";
  // A '|' inside a cell (|ṙ_d|) would end it.
  auto cell = [](const std::string& text) {
    std::string out;
    for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
  };
  for (const Claim& c : claims) {
    const std::string word = to_string(c.verdict);
    md << "| " << cell(c.paper) << " | " << cell(c.ours) << " | "
       << (c.verdict == Verdict::NotConfirmed ? "**" + word + "**" : word) << " | " << cell(c.why)
       << " |\n";
  }
  return md.str();
}

std::vector<Claim> claims_of(const std::vector<Claim>& claims, const std::string& source) {
  std::vector<Claim> out;
  for (const Claim& c : claims)
    if (c.source == source) out.push_back(c);
  return out;
}

bool agrees(double a, double b, double tolerance) { return std::abs(a / b - 1.0) <= tolerance; }

int decade(double v) {
  if (!(v > 0)) return std::numeric_limits<int>::min() / 2;
  return static_cast<int>(std::floor(std::log10(v)));
}

double measured_order(double x1, double y1, double x2, double y2) {
  return std::log(y2 / y1) / std::log(x2 / x1);
}

std::string comparison_text(double ours, double paper, double tolerance) {
  TextStream text;
  text.precision(3);
  if (agrees(ours, paper, tolerance))
    text << "agreed within " << 100 * tolerance << " %";
  else if (paper > ours)
    text << "the paper's is " << paper / ours << " times ours";
  else
    text << "ours is " << ours / paper << " times the paper's";
  return text.str();
}

std::string power_text(double v, int digits) {
  if (!(v > 0) || !std::isfinite(v)) {
    TextStream text;
    text << v;
    return text.str();
  }
  const int e = decade(v);
  const double mantissa = v / std::pow(10.0, e);
  static const char* const superscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string exponent = e < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(e))) exponent += superscript[c - '0'];
  TextStream text;
  if (std::abs(mantissa - 1.0) > 1e-12)
    text << std::fixed << std::setprecision(digits - 1) << mantissa << "·";
  text << "10" << exponent;
  return text.str();
}

std::string number_text(double v, int digits) {
  TextStream text;
  text << std::setprecision(digits) << v;
  return text.str();
}

std::string significant(double v, int digits) {
  TextStream text;
  if (!(v != 0) || !std::isfinite(v)) {
    text << v;
    return text.str();
  }
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
  const double unit = std::pow(10.0, e - digits + 1);
  text << std::fixed << std::setprecision(std::max(0, digits - 1 - e))
       << std::round(v / unit) * unit;
  return text.str();
}

std::string list_text(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return out;
}

}  // namespace tvsolve::experiments
