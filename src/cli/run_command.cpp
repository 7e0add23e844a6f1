// `tvsolve run [FILE.toml]`: one run, its summary on stdout; optionally its trace as CSV,
// its summary as JSON, its figure, checkpoints of its state, or (--dump) the TOML file of
// the command instead; `--resume FILE` continues a run from its checkpoint.
#include "commands.hpp"
#include "run_flags.hpp"
#include "experiment_files.hpp"
#include "signals.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/run_checks.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/files.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/output_file.hpp"
#include "tvsolve/report/output_plan.hpp"
#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/report/run_figure.hpp"
#include "tvsolve/report/summary_json.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/work_budget.hpp"

#include <exception>
#include <iostream>
#include <memory>
#include <set>
#include <streambuf>
#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve::cli {

namespace {

using namespace ::tvsolve::report;

// Checkpoint every this many samples when --checkpoint is given without --checkpoint-every.
constexpr long kDefaultCheckpointEvery = 10000;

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

// The file's experiment (or the defaults), with every flag given on top.
Experiment experiment_of(const RunArgs& a, const Plugins& plugins) {
  Experiment e = a.file.empty() ? Experiment{} : load_experiment(a.file, plugins);
  return a.run.resolve(plugins, *a.cmd, std::move(e));
}

// The ranks past 0 print nothing: their stdout goes nowhere (errors still reach stderr).
void silence_standard_output() {
  struct Discard final : std::streambuf {
    int overflow(int c) override { return traits_type::not_eof(c); }
  };
  static Discard* const discard = new Discard;  // never destroyed: cout may flush at exit
  std::cout.rdbuf(discard);
}

// The run's description (from the flags and file, or the checkpoint resumed) and the
// checks of the flags that need no work.
void describe(RunArgs& a, const Plugins& plugins, Checkpoint& saved, Experiment& e) {
  const CLI::App& cmd = *a.cmd;
  // A path given empty names no file: refused, never read as "none" (the description's own
  // outputs are refused so by their fields).
  for (const auto& [flag, path] : {std::pair<const char*, const std::string*>{"--dump", &a.dump},
                                   {"--checkpoint", &a.checkpoint},
                                   {"--resume", &a.resume}})
    if (cmd.count(flag) > 0 && path->empty())
      throw std::invalid_argument(std::string(flag) + ": the path is empty");
  const bool resuming = !a.resume.empty();
  if (resuming) {
    refuse_description_flags(cmd);
    saved = parse_checkpoint(read_file(a.resume, kMaxCheckpointBytes, "checkpoint"),
                             "checkpoint '" + a.resume + "'");
    e.spec = saved.spec;
    e = a.run.resolve(plugins, cmd, std::move(e));  // its outputs
    if (a.checkpoint.empty()) a.checkpoint = a.resume;  // keeps checkpointing where it was
    if (cmd.count("--checkpoint-every") == 0 && saved.every > 0) a.checkpoint_every = saved.every;
  } else {
    e = experiment_of(a, plugins);
    saved.spec = e.spec;
  }
  if (cmd.count("--checkpoint-every") > 0 && a.checkpoint.empty())
    throw std::invalid_argument("--checkpoint-every needs --checkpoint FILE");
  if (a.checkpoint_every < 1)
    throw std::invalid_argument("--checkpoint-every = " + std::to_string(a.checkpoint_every) +
                                " must be at least 1");
  if (!a.dump.empty() && !a.checkpoint.empty())
    throw std::invalid_argument("--dump writes the experiment file and does not run: no "
                                "--checkpoint beside it");
}

void run(RunArgs& a, int& exit_code) {
  handle_signals(true);
  const Plugins& plugins = builtin_plugins();
  const bool resuming = !a.resume.empty();
  Checkpoint saved;
  Experiment e;
  // Under mpirun: every rank runs one description, a problem spread over the ranks, and
  // rank 0 alone prints and writes. Each step's refusal is agreed on by every rank.
  const ProcessGroup processes = run_processes();
  std::exception_ptr refused;
  try {
    describe(a, plugins, saved, e);
  } catch (...) {
    refused = std::current_exception();
  }
  agree_on_description(processes, refused ? nullptr : &e.spec, refused);
  const RunOutputs& outputs = e.outputs;
  // Every file the command writes, checked together before the first sample.
  OutputPlan plan;
  plan.input("the experiment file", a.file);
  if (a.checkpoint != a.resume) plan.input("the checkpoint of --resume", a.resume);
  plan.output("trace file", outputs.trace, true)
      .output("--json file", outputs.json)
      .output("--plot file", outputs.plot)
      .output("checkpoint file", a.checkpoint);

  // Every check before any work: the output paths, the pieces, the sizes.
  RunParts parts;
  try {
    if (!outputs.plot.empty()) report::check_figure_path(outputs.plot, "--plot");
    parts = make_run(plugins, e.spec);  // collective for a distributed problem
    if (processes.size > 1)
      check_distributed_outputs(*parts.problem, processes, outputs,
                                !a.checkpoint.empty() || !a.resume.empty());
  } catch (...) {
    refused = std::current_exception();
  }
  stop_if_any_refused(processes, refused);
  if (processes.rank != 0) silence_standard_output();
  const bool writes = processes.rank == 0;
  if (!outputs.trace.empty() && outputs.trace_state)
    CsvTraceWriter::check_state_columns(parts.problem->cols());  // a 10^6 state per row is refused
  if (!a.dump.empty()) {  // the file this command corresponds to; it runs with `tvsolve run FILE`
    OutputPlan().input("the experiment file", a.file).output("--dump file", a.dump).check();
    write_file_atomically(a.dump, experiment_toml(e, plugins), "--dump file");
    std::cout << "wrote " << a.dump << " (not run; run it with `tvsolve run " << a.dump << "`)\n";
    exit_code = 0;
    return;
  }
  const bool plot = writes && !outputs.plot.empty();
  const long first = resuming ? saved.progress.next_sample : 0;
  std::unique_ptr<CsvTraceWriter> writer;
  // The checks of the outputs, which only rank 0 writes. Under mpirun every rank then
  // learns whether they passed, so that none starts the run alone when rank 0 refused it.
  try {
    if (plot && !gnuplot_available())  // before the run, not after it
      throw std::invalid_argument("--plot needs gnuplot (Debian's gnuplot-nox), which cannot be run");
    if (writes) plan.check();
    if (writes && !outputs.trace.empty())
      writer = std::make_unique<CsvTraceWriter>(outputs.trace, outputs.trace_state);
    if (writer) check_trace_size(outputs, e.spec.options, *parts.problem, first);
  } catch (...) {
    refused = std::current_exception();
  }
  stop_if_any_refused(processes, refused);

  std::unique_ptr<report::PathRecorder> path;
  RunProgress progress_bar;
  std::vector<Observer*> observers;
  if (writes) observers.push_back(&progress_bar);
  if (writer) observers.push_back(writer.get());
  if (plot) {
    path = report::PathRecorder::for_problem(*parts.problem);
    if (path) observers.push_back(path.get());
  }
  SimulateOptions options = e.spec.options;
  options.keep_trace = plot;  // the figure draws the trace from memory; the summary needs none
  options.interrupt = &interrupt_flag();
  std::string checkpoint_error;
  if (!a.checkpoint.empty()) {
    saved.every = a.checkpoint_every;
    options.checkpoint_every = a.checkpoint_every;
    // A checkpoint that cannot be written stops the run (the previous one stays intact).
    options.checkpoint = [&](const RunState& state) {
      if (!checkpoint_error.empty()) return;
      saved.progress = state;
      try {
        write_file_atomically(a.checkpoint, format_checkpoint(saved), "checkpoint file");
      } catch (const std::exception& error) {
        checkpoint_error = error.what();
        raise_interrupt();
      }
    };
  }
  const auto go = [&] {
    return resuming ? resume(*parts.problem, *parts.stepper, *parts.disturbance, options,
                             saved.progress, observers)
                    : simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0,
                               options, observers);
  };
  Result result;
  try {
    result = go();
  } catch (const std::exception& error) {
    // One rank failing alone (its trace file unwritable mid-run, say) would leave the others
    // waiting in a collective call, and MPI_Finalize with them: every rank is stopped.
    if (processes.size > 1) {
      std::cerr << "tvsolve: error: " << error.what() << " (on rank " << processes.rank
                << "; stopping every rank)\n";
      abort_run_processes(kExitOutputError);
    }
    throw;
  }
  const Summary& s = result.summary;
  std::cout << s.brief_report() << "\n";
  // (brief_report has the solver's iterations, for iterative backends and the ceres stepper)
  if (writer)
    std::cout << "  trace written to " << outputs.trace << " (" << writer->rows()
              << " rows from k = " << first
              << (s.status == RunStatus::Completed ? "" : ", stopped early") << ")\n";
  if (!checkpoint_error.empty()) {
    std::cerr << "tvsolve: error: " << checkpoint_error << "; the run stopped\n";
    exit_code = kExitOutputError;
    return;
  }
  if (s.status == RunStatus::Interrupted && !a.checkpoint.empty())
    std::cout << "  checkpoint written to " << a.checkpoint << "; continue with `tvsolve run "
              << "--resume " << a.checkpoint << "`\n";
  if (writes && !outputs.json.empty()) {
    write_file_atomically(outputs.json, report::summary_json(e, s, plugins), "--json file");
    std::cout << "  summary written to " << outputs.json << "\n";
  }
  if (plot) {
    report::plot_run(outputs.plot, result, path.get());
    std::cout << "  figure written to " << outputs.plot << "\n";
  }
  exit_code = process_exit_code(s.status);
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
      ->capture_default_str();
  cmd->add_option("--resume", args->resume,
                  "continue the run a checkpoint FILE describes (no other description flag)");
  args->run.settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, &exit_code] {
    try {
      run(*args, exit_code);
    } catch (const StoppedByAnotherRank&) {
      exit_code = kExitBadInput;
    }
  });
}

}  // namespace tvsolve::cli
