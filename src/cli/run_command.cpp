// `tvsolve run [FILE.toml]`: one run, its summary on stdout; optionally its trace as CSV,
// its summary as JSON, its figure, checkpoints of its state, or (--dump) the TOML file of
// the command instead; `--resume FILE` continues a run from its checkpoint. The flags become
// a report::RunJob; the library's PreparedRun checks, runs and writes (report/run_job.hpp).
#include "commands.hpp"
#include "run_flags.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/interrupts.hpp"
#include "tvsolve/experiment_file.hpp"
#include "tvsolve/plugin_loader.hpp"
#include "tvsolve/run_checks.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/run_job.hpp"

#include <exception>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

namespace tvsolve::cli {

namespace {

using namespace ::tvsolve::report;

// What the command line says. Each flag given overrides the experiment file's value.
struct RunArgs {
  std::string file;  // a TOML experiment (positional), or none
  RunFlags run;      // the description and the outputs
  std::string dump;
  std::string checkpoint, resume;
  long checkpoint_every = kDefaultCheckpointEvery;
  CLI::App* cmd = nullptr;
};

// A resumed run takes its whole description from the checkpoint; only where
// its outputs go may be given beside --resume.
void refuse_description_flags(const CLI::App& cmd) {
  std::set<std::string> outputs = {"--resume", "--checkpoint", "--checkpoint-every"};
  for (const RunField& f : run_fields())
    if (f.role == FieldRole::Output) outputs.insert("--" + f.key);
  std::string allowed;
  for (const std::string& o : outputs) allowed += (allowed.empty() ? "" : ", ") + o;
  for (const CLI::Option* option : cmd.get_options())
    if (option->count() > 0 && !outputs.count(option->get_name()))
      throw std::invalid_argument(
          (option->get_name().empty() || option->get_name() == "file" ? "an experiment file"
                                                                      : option->get_name()) +
          " cannot be given with --resume: the run is described by its checkpoint (only " +
          allowed + " may be)");
}

// The job the flags describe (from the flags and file, or the checkpoint resumed) and the
// checks of the flags that need no work.
RunJob describe(const RunArgs& a, const Plugins& plugins) {
  const CLI::App& cmd = *a.cmd;
  // A path given empty names no file: refused, never read as "none" (the description's own
  // outputs are refused so by their fields).
  for (const auto& [flag, path] : {std::pair<const char*, const std::string*>{"--dump", &a.dump},
                                   {"--checkpoint", &a.checkpoint},
                                   {"--resume", &a.resume}})
    if (cmd.count(flag) > 0 && path->empty())
      throw std::invalid_argument(std::string(flag) + ": the path is empty");
  RunJob job;
  job.input = a.file;
  job.resume = a.resume;
  job.checkpoint = a.checkpoint;
  job.checkpoint_every = a.checkpoint_every;
  if (!a.resume.empty()) {
    refuse_description_flags(cmd);
    job.saved = read_checkpoint_file(a.resume);
    load_missing_plugins(plugin_set(), job.saved.spec.plugins);  // its run needs them again
    resume_job(job, cmd.count("--checkpoint-every") > 0);
    job.experiment = a.run.resolve(plugins, cmd, std::move(job.experiment));  // its outputs
  } else {
    const auto flags = [&](Experiment e) { return a.run.resolve(plugins, cmd, std::move(e)); };
    job.experiment = a.file.empty() ? flags({}) : load_experiment_file(a.file, plugin_set(), flags);
  }
  if (cmd.count("--checkpoint-every") > 0 && job.checkpoint.empty())
    throw std::invalid_argument("--checkpoint-every needs --checkpoint FILE");
  if (job.checkpoint_every < 1)
    throw std::invalid_argument("--checkpoint-every = " + std::to_string(job.checkpoint_every) +
                                " must be at least 1");
  if (!a.dump.empty() && !job.checkpoint.empty())
    throw std::invalid_argument("--dump writes the experiment file and does not run: no "
                                "--checkpoint beside it");
  return job;
}

void run(const RunArgs& a, int& exit_code) {
  handle_signals(true);
  const Plugins& plugins = plugin_set();
  // Under mpirun: every rank runs one description, a problem spread over the ranks, and
  // rank 0 alone prints and writes. Each step's refusal is agreed on by every rank.
  const ProcessGroup processes = run_processes();
  RunJob job;
  std::exception_ptr refused;
  try {
    job = describe(a, plugins);
  } catch (...) {
    refused = std::current_exception();
  }
  agree_on_description(processes, refused ? nullptr : &job.experiment.spec, refused);
  job.processes = processes;
  job.interrupt = &interrupt_flag();
  job.abort_processes = abort_run_processes;
  job.spelled = [](const std::string& key) { return "--" + key; };
  job.continue_command = [](const std::string& c) { return "tvsolve run --resume " + c; };
  PreparedRun prepared(plugins, std::move(job));
  if (processes.rank != 0) silence_standard_output();
  if (!a.dump.empty()) {  // the file this command corresponds to; it runs with `tvsolve run FILE`
    OutputPlan().input("the experiment file", a.file).output("--dump file", a.dump).check();
    write_file_atomically(a.dump, experiment_to_toml(prepared.job().experiment, plugins),
                          "--dump file");
    std::cout << "wrote " << a.dump << " (not run; run it with `tvsolve run " << a.dump << "`)\n";
    exit_code = 0;
    return;
  }
  const RunStatus status = prepared.run(plugins, std::cout).summary.status;
  exit_code = process_exit_code(status);
  leave_if_stopped_by_launcher(status, processes);  // under mpirun, exit_code: 130
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "one run of one stepper on one problem");
  args->cmd = cmd;
  cmd->add_option("file", args->file,
                  "a TOML experiment file (docs/toml.md); the flags given override its values")
      ->check(CLI::ExistingFile);
  args->run.add_to(*cmd, true);
  cmd->add_option("--dump", args->dump,
                  "write the TOML file of this command (flags and file merged) and do not run");
  cmd->add_option("--checkpoint", args->checkpoint,
                  "write the run's whole state to FILE every --checkpoint-every samples and when "
                  "interrupted");
  cmd->add_option("--checkpoint-every", args->checkpoint_every, "samples between checkpoints")
      ->transform(count_of<long>())
      ->capture_default_str();
  cmd->add_option("--resume", args->resume,
                  "continue the run a checkpoint FILE describes (no other description flag)");
  args->run.settings.add_to(*cmd, plugin_set());
  cmd->callback([args, &exit_code] {
    try {
      run(*args, exit_code);
    } catch (const StoppedByAnotherRank&) {
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace tvsolve::cli
