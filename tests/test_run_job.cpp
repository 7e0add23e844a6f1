// A run with its outputs as library work (report/run_job.hpp): what `tvsolve run` wires from its
// flags, called here as any front end would. A job writes its trace, summary and checkpoints, and
// a job resumed from its own last checkpoint ends as the uninterrupted job did.
#include "cli_process.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/report/run_job.hpp"

#include <catch2/catch.hpp>

#include <sstream>

namespace {

using namespace tvsolve;
using tvsolve_test::ScratchFolder;

report::RunJob paper_job(const ScratchFolder& dir) {
  report::RunJob job;
  job.experiment.spec.problem = "paper-linear";
  job.experiment.spec.stepper = "mni";
  job.experiment.spec.noise = {"uniform:200,2"};
  job.experiment.spec.options.tf = 3.0;
  job.experiment.outputs.trace = dir / "trace.csv";
  job.experiment.outputs.json = dir / "summary.json";
  job.checkpoint = dir / "state.checkpoint";
  job.checkpoint_every = 70;  // 300 samples: the last checkpoint is at k = 280
  return job;
}

}  // namespace

TEST_CASE("a run job writes its outputs, and resumed from its checkpoint ends as it did",
          "[run-job][checkpoint]") {
  const Plugins& plugins = builtin_plugins();
  ScratchFolder dir;
  std::ostringstream out;
  const Result whole = report::PreparedRun(plugins, paper_job(dir)).run(plugins, out);
  REQUIRE(whole.summary.status == RunStatus::Completed);
  CHECK_THAT(out.str(), Catch::Contains("trace written to " + (dir / "trace.csv") +
                                        " (300 rows from k = 0)") &&
                            Catch::Contains("summary written to " + (dir / "summary.json")));
  CHECK_THAT(tvsolve_test::read_text(dir / "summary.json"), Catch::Contains("\"status\""));

  const Checkpoint saved = report::read_checkpoint_file(dir / "state.checkpoint");
  CHECK(saved.every == 70);
  CHECK(saved.progress.next_sample == 280);

  // Resumed: the description is the checkpoint's, whatever the job said; checkpoints go on in
  // the file resumed, at its cadence.
  report::RunJob job;
  job.experiment.spec.stepper = "nri";  // replaced by the checkpoint's
  job.experiment.outputs.trace = dir / "rest.csv";
  job.resume = dir / "state.checkpoint";
  job.saved = saved;
  report::resume_job(job, false);
  CHECK(job.experiment.spec.stepper == "mni");
  CHECK(job.checkpoint == job.resume);
  CHECK(job.checkpoint_every == 70);
  std::ostringstream rest_out;
  const Result rest = report::PreparedRun(plugins, job).run(plugins, rest_out);
  CHECK_THAT(rest_out.str(), Catch::Contains("(20 rows from k = 280)"));
  CHECK(rest.summary.status == RunStatus::Completed);
  CHECK(rest.summary.steps == whole.summary.steps);
  CHECK(rest.summary.mssre == whole.summary.mssre);  // bit for bit
}

TEST_CASE("a run job refuses its outputs before the first sample", "[run-job][bad-input]") {
  const Plugins& plugins = builtin_plugins();
  ScratchFolder dir;
  report::RunJob job = paper_job(dir);
  job.checkpoint = job.experiment.outputs.trace;
  std::ostringstream out;
  report::PreparedRun prepared(plugins, job);
  CHECK_THROWS_WITH(prepared.run(plugins, out),
                    "trace file and checkpoint file name the same file '" + (dir / "trace.csv") +
                        "': give each output a file of its own");
  CHECK(out.str().empty());
  CHECK(dir.names().empty());
}
