#include "tvsolve/experiments/reporting.hpp"

#include "tvsolve/report/files.hpp"

namespace tvsolve::experiments {

std::string report_head(const std::string& reproduction, const std::string& title,
                        const std::vector<Claim>& claims) {
  std::string head = report::generated_banner(reproduction) + "# " + title + "\n\n" +
                     status_line(claims_of(claims, "")) + "\n\n";
  const std::vector<Claim> baseline = claims_of(claims, kBaselineSource);
  if (!baseline.empty())
    head += "**The `ceres` baseline** (docs/ceres.md): " + verdict_counts(baseline) +
            " — where solving each sample to convergence wins and where it loses, below.\n\n";
  return head;
}

std::string figure_links(const std::vector<report::Figure>& figures) {
  std::string out;
  for (std::size_t i = 0; i < figures.size(); ++i)
    out += (i ? "\n" : "") + ("![" + figures[i].caption + "](" + figures[i].file + ")\n");
  return out;
}

report::Report make_report(const std::string& name, const std::string& markdown,
                           const std::string& csv, const std::string& console,
                           const std::vector<Claim>& claims, std::vector<report::Figure> figures) {
  report::Report r;
  r.name = name;
  r.markdown = markdown;
  r.csv = csv;
  r.console = console + verdict_lines(claims);
  r.figures = std::move(figures);
  return r;
}

}  // namespace tvsolve::experiments
