#include "tvsolve/report/run_figure.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/input_file.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include <algorithm>
#include <sstream>
#include <limits>
#include <stdexcept>

namespace tvsolve::report {

std::unique_ptr<PathRecorder> PathRecorder::for_problem(const Problem& problem) {
  const Path* path = problem.tracked_path();
  if (!path) return nullptr;
  return std::unique_ptr<PathRecorder>(new PathRecorder(problem, *path));
}

PathRecorder::PathRecorder(const Problem& problem, const Path& path)
    : problem_(problem), path_(path) {}

void PathRecorder::on_start(const Problem&, const SimulateOptions&) {
  prepare_evaluation(problem_, eval_);
  table_ = DataTable{};
  table_.columns = {"t", "xd", "yd", "zd", "x", "y", "z"};
  low_.setConstant(std::numeric_limits<double>::infinity());
  high_ = -low_;
}

bool PathRecorder::planar() const {
  const Eigen::Vector3d extent = (high_ - low_).cwiseMax(0.0);
  return extent.z() <= 0.01 * std::max(extent.x(), extent.y());
}

void PathRecorder::on_sample(const Sample& sample, const Eigen::VectorXd& x_k) {
  eval_.failed = false;
  problem_.evaluate(x_k, sample.t, EvalRequest{}, eval_);
  if (eval_.failed) return;  // the run stops there too
  const Eigen::Vector3d desired = path_.position(sample.t);
  const Eigen::Vector3d actual = desired + eval_.f.head<3>();
  low_ = low_.cwiseMin(desired);
  high_ = high_.cwiseMax(desired);
  table_.add_row(
      {sample.t, desired.x(), desired.y(), desired.z(), actual.x(), actual.y(), actual.z()});
}

DataTable residual_table(const std::vector<Sample>& trace) {
  DataTable table;
  table.columns = {"k", "t", "residual"};
  for (const Sample& s : trace) table.add_row({static_cast<double>(s.k), s.t, s.residual});
  return table;
}

DataTable read_trace(const std::string& path) {
  std::istringstream in(read_file(path, kMaxTraceBytes, "trace"));
  std::string line;
  if (!std::getline(in, line) || line.rfind("k,t,residual", 0) != 0)
    throw std::invalid_argument("'" + path + "' is not a trace: its header does not start k,t,residual");
  DataTable table;
  table.columns = {"k", "t", "residual"};
  for (long number = 2; std::getline(in, line); ++number) {
    std::vector<double> row;
    std::size_t start = 0;
    for (int column = 0; column < 3; ++column) {
      const std::size_t comma = line.find(',', start);
      row.push_back(parse_double(line.substr(start, comma - start),
                                 path + ", line " + std::to_string(number)));
      if (comma == std::string::npos && column < 2)
        throw std::invalid_argument(path + ", line " + std::to_string(number) +
                                    ": expected k,t,residual");
      start = comma + 1;
    }
    table.add_row(row);
  }
  return table;
}

void check_figure_path(const std::string& path, const std::string& what) {
  auto ends = [&](const std::string& suffix) {
    return path.size() > suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (!ends(".png") && !ends(".svg"))
    throw std::invalid_argument(what + " '" + path + "': the figure must be FILE.png or FILE.svg");
}

void plot_traces(const std::string& out, const std::string& title,
                 const std::vector<DataTable>& traces,
                 const std::vector<std::string>& labels, const DataTable* path,
                 bool planar) {
  if (!gnuplot_available())
    throw std::runtime_error("the figure " + out +
                             " needs gnuplot (Debian's gnuplot-nox), which cannot be run");
  const int panels = path ? 2 : 1;
  Figure figure = make_figure(out, title, "", panels, 640, 480);
  std::vector<Plot> plots(1);
  plots[0].title = "residual";
  plots[0].ylabel = "||f(x_k, t_k)||_2";
  plots[0].log_y = true;
  plots[0].key = traces.size() > 1 ? "top right" : "off";
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const std::string name = "trace" + std::to_string(i);
    figure.data[name] = traces[i];
    plots[0].series.push_back({name, labels[i], "2", "3", "", "lines lw 2"});
  }
  if (path) {
    figure.data["path"] = *path;
    Plot panel;
    panel.title = "end-effector path";
    panel.xlabel = "x (m)";
    panel.ylabel = "y (m)";
    panel.zlabel = "z (m)";
    panel.equal_axes = true;
    panel.key = "top right";
    panel.series.push_back({"path", "desired", "2", "3", planar ? "" : "4", "lines lw 3 dt 2"});
    panel.series.push_back({"path", "actual", "5", "6", planar ? "" : "7", "lines lw 1.5"});
    plots.push_back(panel);
  }
  figure.plots = plots;
  write_file_atomically(out, draw_figure(figure));
}

void plot_run(const std::string& out, const Result& result, const PathRecorder* path) {
  const Summary& s = result.summary;
  const std::string title = s.problem + ", " + s.stepper + " (" + s.backend + "), noise " +
                            s.disturbance + ", dt " + format_number(s.dt);
  plot_traces(out, title, {residual_table(result.trace)}, {s.stepper},
              path ? &path->table() : nullptr, path && path->planar());
}

}  // namespace tvsolve::report
