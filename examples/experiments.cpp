// The experiment API from a program: one cell of seed 000's Table I and one
// case of its PUMA 560 experiment, each run through the plugin set and
// printed beside the paper's number. The whole reproductions are
// compute_table1 / compute_puma560 with assess_* and render_* after them.
#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/puma560.hpp"
#include "tvsolve/experiments/table1.hpp"

#include <cmath>
#include <iostream>

int main() {
  using namespace tvsolve::experiments;
  const tvsolve::Plugins& plugins = tvsolve::builtin_plugins();

  // Table I: MNI at Δ = 0.01 under the constant noise ω = 200.
  const Table1Options table1;  // the paper's constants
  const auto system =
      plugins.problem("paper-linear", tvsolve::Config().set("m", table1.m).set("n", table1.n));
  const Table1Noise& constant = table1.noises[1];
  const Table1Cell cell = run_table1_cell(plugins, *system, table1, table1.methods[0], table1.gain,
                                          table1.dts[0], constant);
  const double mssre = cell.mssre(table1.well_conditioned);
  std::cout << "Table I, " << table1.methods[0].label << ", dt = " << table1.dts[0] << ", "
            << constant.label << ": MSSRE " << mssre << " over t in ["
            << table1.well_conditioned.t_begin << ", " << table1.well_conditioned.t_end
            << "), paper " << table1_paper_mssre("MNI", table1.dts[0], constant.key) << ", ACTPU "
            << cell.summary.actpu << " s\n";

  // PUMA 560: MNI at the seed's velocity level, zero noise.
  const Puma560Options puma;
  const auto arm = plugins.problem("puma560-tricuspid");
  const TrackingRun run =
      run_puma560_case(plugins, *arm, puma, puma.methods[0], puma.noises[0], Level::Velocity);
  const double error = max_error(run, 0.0, puma.duration);
  std::cout << "PUMA 560, " << puma.methods[0].label << ", velocity level, " << puma.noises[0].label
            << ": max position error " << error << " m over " << run.summary.samples << " samples ("
            << tvsolve::to_string(run.summary.status) << "), the seed's bound " << puma.bound
            << " m\n";

  const bool ok = cell.summary.status == tvsolve::RunStatus::Completed && std::isfinite(mssre) &&
                  run.summary.status == tvsolve::RunStatus::Completed && std::isfinite(error);
  return ok ? 0 : 1;
}
