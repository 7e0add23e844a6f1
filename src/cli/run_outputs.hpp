// What `tvsolve run` writes besides its summary: the TOML of the run (--dump),
// the summary as JSON (--json) and the figure (--plot); and `tvsolve plot`.
#pragma once

#include "tvsolve/experiment.hpp"
#include "tvsolve/plugins.hpp"
#include "tvsolve/problems/path.hpp"
#include "tvsolve/report/figure.hpp"
#include "tvsolve/simulate.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace tvsolve::cli {

// The experiment of a TOML file, and the TOML of an experiment; both throw
// std::invalid_argument when this build has no TOML support.
Experiment load_experiment(const std::string& path, const Plugins& plugins);
std::string experiment_toml(const Experiment& experiment, const Plugins& plugins);

// For a tracking problem (a serial arm or the Stewart platform on a path): records
// the desired position r_d(t_k) and the actual one p(x_k) = r_d(t_k) + f(x_k, t_k)
// of every sample, in memory, as the table `t,xd,yd,zd,x,y,z` of a figure.
class PathRecorder final : public Observer {
 public:
  // nullptr when `problem` tracks no path.
  static std::unique_ptr<PathRecorder> for_problem(const Problem& problem);
  void on_start(const Problem& problem, const SimulateOptions& options) override;
  void on_sample(const Sample& sample, const Eigen::VectorXd& x_k) override;
  const report::DataTable& table() const { return table_; }
  // True when the desired path stays in a plane z = const (to 1% of its extent in x and y).
  bool planar() const;

 private:
  PathRecorder(const Problem& problem, const Path& path);
  const Problem& problem_;
  const Path& path_;
  Evaluation eval_;
  report::DataTable table_;
  Eigen::Vector3d low_, high_;  // the desired path's bounding box
};

// A run's residuals as the table `k,t,residual` of a figure.
report::DataTable residual_table(const std::vector<Sample>& trace);
// The first three columns (k,t,residual) of a CSV trace written by `run --trace`.
// Throws std::invalid_argument naming the file and line when it is not one.
report::DataTable read_trace(const std::string& path);

// Throws std::invalid_argument unless `path` ends in .png or .svg; `flag` names it.
void check_figure_path(const std::string& path, const std::string& flag);

// Draws the residual of each trace against t on a log axis, overlaid, into FILE.png or
// FILE.svg; with `path` (PathRecorder's), a second panel with the desired and the
// actual path, in the x-y plane when `planar`, else in 3-D.
void plot_traces(const std::string& out, const std::string& title,
                 const std::vector<report::DataTable>& traces,
                 const std::vector<std::string>& labels, const report::DataTable* path = nullptr,
                 bool planar = true);

// `tvsolve plot A.csv B.csv … --out FILE.png`: traces of earlier runs, overlaid.
void add_plot_command(CLI::App& app, int& exit_code);

}  // namespace tvsolve::cli
