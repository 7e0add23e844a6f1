// The skeleton every reproduction's report shares, so that its render step
// writes only what is its own: the head of the Markdown (the generated-file
// banner, the title, the status line of the claims), the links to its
// figures, and the report value with the verdicts on the console.
#pragma once

#include "tvsolve/experiments/claims.hpp"

#include "tvsolve/report/report.hpp"

#include <string>
#include <vector>

namespace tvsolve::experiments {

// The banner naming `reproduction`'s command and source, "# title", the status
// line of the paper's claims and, when there are any, the baseline's.
std::string report_head(const std::string& reproduction, const std::string& title,
                        const std::vector<Claim>& claims);
// "![caption](file)", one a paragraph, ending in a newline.
std::string figure_links(const std::vector<report::Figure>& figures);
// The report, its console followed by one line per claim's verdict.
report::Report make_report(const std::string& name, const std::string& markdown,
                           const std::string& csv, const std::string& console,
                           const std::vector<Claim>& claims, std::vector<report::Figure> figures);

}  // namespace tvsolve::experiments
