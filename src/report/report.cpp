#include "tvsolve/report/report.hpp"

#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include <stdexcept>

namespace tvsolve::report {

std::vector<std::string> write_report(const Report& report, const std::string& out, bool figures) {
  if (report.name.empty()) throw std::runtime_error("a report needs a name");
  // Every figure first: the step that can fail after the experiment has run.
  std::vector<std::pair<std::string, std::string>> files;  // path, content
  if (figures)
    for (const Figure& figure : report.figures)
      files.emplace_back(out + "/" + figure.file, draw_figure(figure));
  files.emplace(files.begin(), out + "/" + report.name + ".md", report.markdown);
  files.emplace(files.begin(), out + "/" + report.name + ".csv", report.csv);
  make_directories(out);
  std::vector<std::string> written;
  for (const auto& [path, content] : files) {
    write_file_atomically(path, content);
    written.push_back(path);
  }
  return written;
}

std::string written_text(const Report& report, const std::string& out, bool figures) {
  std::string text = "wrote " + out + "/" + report.name + ".md, " + report.name + ".csv";
  if (figures && !report.figures.empty()) {
    const std::size_t n = report.figures.size();
    text += n == 1 ? ", " + report.figures.front().file : " and " + std::to_string(n) + " figures";
  }
  return text;
}

}  // namespace tvsolve::report
