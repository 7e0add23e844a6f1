// The figure of a run (`tvsolve run --plot`, `tvsolve plot`, tvsolve.run(plot=…)): the residual
// of one or more traces against t on a log axis, and for a problem that tracks a path
// (Problem::tracked_path) a second panel with the desired and the actual path.
#pragma once

#include "tvsolve/problems/path.hpp"
#include "tvsolve/report/figure.hpp"
#include "tvsolve/simulate.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tvsolve::report {

// Records the desired position r_d(t_k) and the actual one p(x_k) = r_d(t_k) + f(x_k, t_k) of
// every sample, in memory, as the table `t,xd,yd,zd,x,y,z` of a figure.
class PathRecorder final : public Observer {
 public:
  // nullptr when `problem` tracks no path.
  static std::unique_ptr<PathRecorder> for_problem(const Problem& problem);
  void on_start(const Problem& problem, const SimulateOptions& options) override;
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override;
  const DataTable& table() const { return table_; }
  // True when the desired path stays in a plane z = const (to 1% of its extent in x and y).
  bool planar() const;

 private:
  PathRecorder(const Problem& problem, const Path& path);
  const Problem& problem_;
  const Path& path_;
  Evaluation eval_;
  DataTable table_;
  Eigen::Vector3d low_, high_;  // the desired path's bounding box
};

// A run's residuals as the table `k,t,residual` of a figure.
DataTable residual_table(const std::vector<Sample>& trace);
// The first three columns (k,t,residual) of a CSV trace (CsvTraceWriter's). Throws
// std::invalid_argument naming the file and line when it is not one.
DataTable read_trace(const std::string& path);

// Throws std::invalid_argument unless `path` ends in .png or .svg; `what` names it.
void check_figure_path(const std::string& path, const std::string& what);

// Draws the residual of each trace against t on a log axis, overlaid, into FILE.png or
// FILE.svg; with `path` (PathRecorder's), a second panel with the desired and the actual
// path, in the x-y plane when `planar`, else in 3-D.
void plot_traces(const std::string& out, const std::string& title,
                 const std::vector<DataTable>& traces, const std::vector<std::string>& labels,
                 const DataTable* path = nullptr, bool planar = true);

// The figure of one finished run: its residual and, when recorded, its path.
void plot_run(const std::string& out, const Result& result, const PathRecorder* path);

}  // namespace tvsolve::report
