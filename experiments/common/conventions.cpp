#include "tvsolve/experiments/conventions.hpp"

#include <sstream>
#include <stdexcept>

namespace tvsolve::experiments {

std::vector<std::size_t> ConventionsTable::changing() const {
  std::vector<std::size_t> out;
  for (std::size_t v = 1; v < keys.size(); ++v)
    for (const ConventionRow& row : rows)
      if (row.cells.at(v).verdict != row.cells.at(0).verdict) {
        out.push_back(v);
        break;
      }
  return out;
}

std::vector<std::string> ConventionsTable::confirmed_under(std::size_t row) const {
  std::vector<std::string> out;
  for (std::size_t v = 0; v < keys.size(); ++v)
    if (rows.at(row).cells.at(v).verdict == Verdict::Confirmed) out.push_back(keys[v]);
  return out;
}

const ConventionCell& ConventionsTable::cell(const std::string& claim,
                                             const std::string& variant) const {
  for (const ConventionRow& row : rows) {
    if (row.key != claim) continue;
    for (std::size_t v = 0; v < keys.size(); ++v)
      if (keys[v] == variant) return row.cells.at(v);
    throw std::out_of_range("conventions table: no variant '" + variant + "'");
  }
  throw std::out_of_range("conventions table: no claim '" + claim + "'");
}

std::string figure_text(const Claim& claim) {
  // At most four numbers: the cell is a pointer to the claims table, not a copy of it.
  constexpr std::size_t kShown = 4;
  std::string out;
  std::size_t shown = 0;
  for (const auto& [name, value] : claim.numbers) {
    if (shown == kShown) {
      out += ", …";
      break;
    }
    out += (out.empty() ? "" : ", ") + name + " " + number_text(value, 3);
    ++shown;
  }
  return out.empty() ? "—" : out;
}

ConventionsTable conventions_table(const std::string& default_label,
                                   const std::vector<Claim>& defaults,
                                   const std::vector<std::string>& keys,
                                   const std::vector<std::string>& labels,
                                   const std::vector<std::vector<Claim>>& variants) {
  if (keys.size() != variants.size() || labels.size() != variants.size())
    throw std::invalid_argument("conventions_table: one key and label a variant");
  ConventionsTable t;
  t.keys.push_back("default");
  t.labels.push_back(default_label);
  t.keys.insert(t.keys.end(), keys.begin(), keys.end());
  t.labels.insert(t.labels.end(), labels.begin(), labels.end());
  for (const Claim& claim : claims_of(defaults, "")) {
    ConventionRow row{claim.key, claim.paper, {{figure_text(claim), claim.verdict}}};
    for (const std::vector<Claim>& claims : variants) {
      ConventionCell cell{"not assessed", Verdict::NotConfirmed};
      for (const Claim& c : claims)
        if (c.key == claim.key && c.source.empty()) cell = {figure_text(c), c.verdict};
      row.cells.push_back(cell);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string conventions_markdown(const ConventionsTable& t) {
  const std::vector<std::size_t> changing = t.changing();
  std::ostringstream md;
  md << "## Conventions: which reading of the paper confirms which claim\n\n"
     << "The paper leaves these conventions open (docs/papers.md); each was run in full and "
        "assessed again. ";
  std::vector<std::string> quiet;
  for (std::size_t v = 1; v < t.keys.size(); ++v) {
    bool changes = false;
    for (std::size_t c : changing) changes = changes || c == v;
    if (!changes) quiet.push_back("`" + t.keys[v] + "` (" + t.labels[v] + ")");
  }
  if (!quiet.empty()) md << "Changing no verdict, not shown: " << list_text(quiet) << ". ";
  md << "A column for each variant that changes a verdict; each cell is the numbers the "
        "verdict was decided on, then the verdict.\n\n";
  md << "| claim | `default`: " << t.labels[0];
  for (std::size_t v : changing) md << " | `" << t.keys[v] << "`: " << t.labels[v];
  md << " | confirmed under |\n|---|---";
  for (std::size_t i = 0; i < changing.size(); ++i) md << "|---";
  md << "|---|\n";
  const auto cell_text = [](const ConventionCell& c) {
    const std::string verdict = to_string(c.verdict);
    return c.figure + ": " + (c.verdict == Verdict::Confirmed ? verdict : "**" + verdict + "**");
  };
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const ConventionRow& row = t.rows[r];
    md << "| " << row.paper << " (`" << row.key << "`) | " << cell_text(row.cells[0]);
    for (std::size_t v : changing) md << " | " << cell_text(row.cells[v]);
    std::vector<std::string> under;
    for (const std::string& key : t.confirmed_under(r)) under.push_back("`" + key + "`");
    md << " | " << (under.empty() ? "none" : list_text(under)) << " |\n";
  }
  return md.str();
}

}  // namespace tvsolve::experiments
