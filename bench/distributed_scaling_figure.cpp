// The figure of docs/results/distributed-scaling.md from its CSV (scripts/bench-distributed.sh
// writes both; `--report-only` draws it again from the committed CSV without measuring):
//
//     distributed_scaling_figure docs/results/distributed-scaling.csv docs/results
//
// writes distributed-scaling.png: the steady time per sample and the peak memory per rank
// against the ranks, one line per backend, noise and n, drawn by gnuplot through the report
// layer (an argument vector, the numbers as data).
#include "tvsolve/report/figure.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& line, char by) {
  std::vector<std::string> items;
  std::stringstream in(line);
  for (std::string item; std::getline(in, item, by);) items.push_back(item);
  return items;
}

// "99;100" (a value per rank) → their mean.
double mean_of(const std::string& cell) {
  double sum = 0;
  const std::vector<std::string> values = split(cell, ';');
  for (const std::string& v : values) sum += std::stod(v);
  return sum / static_cast<double>(values.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: distributed_scaling_figure FILE.csv OUT_FOLDER\n";
    return 2;
  }
  try {
    std::ifstream in(argv[1]);
    if (!in) throw std::runtime_error(std::string("cannot read ") + argv[1]);
    std::map<std::string, std::size_t> column;
    std::map<std::string, tvsolve::report::DataTable> series;  // "backend, noise, n" → rows
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      // The noise "uniform:0,2" holds the CSV's separator: the cells around it are counted
      // from the ends.
      std::vector<std::string> cells = split(line, ',');
      if (column.empty()) {
        for (std::size_t i = 0; i < cells.size(); ++i) column[cells[i]] = i;
        continue;
      }
      const std::size_t extra = cells.size() - column.size();
      const auto cell = [&](const std::string& name) {
        const std::size_t i = column.at(name);
        return cells.at(i > column.at("noise") ? i + extra : i);
      };
      std::string noise = cells.at(column.at("noise"));
      for (std::size_t i = 1; i <= extra; ++i) noise += "," + cells.at(column.at("noise") + i);
      if (cell("status") != "completed") continue;
      const std::string name = cell("backend") + ", " + noise + ", n = " + cell("n");
      tvsolve::report::DataTable& t = series[name];
      t.columns = {"ranks", "sample_s", "peak_rss_mb_per_rank"};
      t.add_row({std::stod(cell("ranks")), std::stod(cell("sample_s")),
                 mean_of(cell("peak_rss_mb_per_rank"))});
    }
    if (series.empty()) throw std::runtime_error(std::string("no completed rows in ") + argv[1]);
    tvsolve::report::Figure figure = tvsolve::report::make_figure(
        "distributed-scaling.png", "Distributed scaling (scripts/bench-distributed.sh)",
        "time per sample and memory per rank against the ranks", 2, 560, 420);
    tvsolve::report::Plot time, memory;
    time.title = "steady time per sample";
    time.ylabel = "s per sample";
    time.log_y = true;
    memory.title = "peak memory per rank (mean over the ranks)";
    memory.ylabel = "MB";
    for (tvsolve::report::Plot* p : {&time, &memory}) p->xlabel = "MPI ranks";
    for (const auto& [name, table] : series) {
      figure.data[name] = table;
      time.series.push_back({name, name, "1", "2", "", "linespoints lw 2 pt 7"});
      memory.series.push_back({name, name, "1", "3", "", "linespoints lw 2 pt 7"});
    }
    figure.plots = {time, memory};
    const std::string path = std::string(argv[2]) + "/" + figure.file;
    tvsolve::report::write_file_atomically(path, tvsolve::report::draw_figure(figure), "figure");
    std::cout << "wrote " << path << "\n";
  } catch (const std::exception& e) {
    std::cerr << "distributed_scaling_figure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
