// `tvsolve run`: one run, its summary on stdout, optionally its trace as CSV,
// checkpoints of its state, and the resumption of a run from one.
#include "commands.hpp"
#include "plugin_flags.hpp"
#include "signals.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/output_file.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/work_budget.hpp"

#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>

namespace tvsolve::cli {

int exit_code_for(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return 0;
    case RunStatus::Diverged: return 3;
    case RunStatus::NonFinite: return 4;
    case RunStatus::Singular: return 5;
    case RunStatus::EvaluationFailed: return 6;
    case RunStatus::NotConverged: return 7;
    case RunStatus::Interrupted: return kExitInterrupted;
  }
  return 1;
}

namespace {

// Checkpoint every this many samples when --checkpoint is given without --checkpoint-every.
constexpr long kDefaultCheckpointEvery = 10000;

struct RunArgs {
  RunSpec spec;
  std::string x0, window, trace, injection = "scaled";
  bool trace_state = false;
  std::string checkpoint, resume;
  long checkpoint_every = kDefaultCheckpointEvery;
  PluginFlags settings;
};

// A resumed run takes its whole description from the checkpoint; only where
// its outputs go may be given beside --resume.
void refuse_description_flags(const CLI::App& cmd) {
  static const std::set<std::string> outputs = {"--resume", "--trace", "--trace-state",
                                                "--checkpoint", "--checkpoint-every"};
  for (const CLI::Option* option : cmd.get_options())
    if (option->count() > 0 && !outputs.count(option->get_name()))
      throw std::invalid_argument(option->get_name() +
                                  " cannot be given with --resume: the run is described by its "
                                  "checkpoint (only --trace, --trace-state, --checkpoint and "
                                  "--checkpoint-every may be)");
}

// The run as flags describe it.
void describe_from_flags(RunArgs& a, const Plugins& plugins) {
  RunSpec& spec = a.spec;
  spec.options.injection = parse_noise_injection(a.injection);
  if (!a.window.empty()) spec.options.window = parse_window(a.window);
  spec.options.window_set = !a.window.empty();
  if (!a.x0.empty()) spec.x0 = parse_doubles(a.x0, "--x0");
  assign_settings(plugins, spec, a.settings.collect());
}

// The trace of samples first … count−1, refused up front when it would not
// fit the limits or the free space of its folder.
void check_trace_size(const RunArgs& a, const Problem& problem, long first) {
  const long rows = a.spec.options.sample_count() - first;
  const long columns = 3 + (a.trace_state ? problem.cols() : 0);
  WorkEstimate trace;
  trace.samples_per_run = static_cast<double>(rows);
  trace.output_bytes = static_cast<double>(rows) * CsvTraceWriter::row_bytes(columns);
  check_work_budget("--trace (" + format_number(static_cast<double>(rows)) + " rows of " +
                        std::to_string(columns) + " columns)",
                    trace);
  const double free = report::free_bytes_beside(a.trace);
  if (free >= 0 && trace.output_bytes > free)
    throw std::invalid_argument("--trace '" + a.trace + "' would take about " +
                                format_bytes(trace.output_bytes) + " (" +
                                format_number(static_cast<double>(rows)) + " rows of " +
                                std::to_string(columns) + " columns); its folder has " +
                                format_bytes(free) + " free");
}

void run(RunArgs& a, const CLI::App& cmd, int& exit_code) {
  handle_signals(true);
  const Plugins& plugins = builtin_plugins();
  const bool resuming = !a.resume.empty();
  Checkpoint saved;
  if (resuming) {
    refuse_description_flags(cmd);
    saved = parse_checkpoint(report::read_file(a.resume, kMaxCheckpointBytes, "checkpoint"),
                             "checkpoint '" + a.resume + "'");
    a.spec = saved.spec;
    if (a.checkpoint.empty()) a.checkpoint = a.resume;  // keeps checkpointing where it was
    if (cmd.count("--checkpoint-every") == 0 && saved.every > 0) a.checkpoint_every = saved.every;
  } else {
    describe_from_flags(a, plugins);
    saved.spec = a.spec;
  }
  if (cmd.count("--checkpoint-every") > 0 && a.checkpoint.empty())
    throw std::invalid_argument("--checkpoint-every needs --checkpoint FILE");
  if (a.checkpoint_every < 1)
    throw std::invalid_argument("--checkpoint-every = " + std::to_string(a.checkpoint_every) +
                                " must be at least 1");
  RunSpec& spec = a.spec;
  spec.options.keep_trace = false;  // the summary needs no trace in memory

  // Every check before any work: the output paths, the pieces, the sizes.
  std::unique_ptr<CsvTraceWriter> writer;
  if (!a.trace.empty()) writer = std::make_unique<CsvTraceWriter>(a.trace, a.trace_state);
  if (!a.checkpoint.empty()) report::check_output_path(a.checkpoint, "checkpoint file");
  RunParts parts = make_run(plugins, spec);
  const long first = resuming ? saved.progress.next_sample : 0;
  if (writer) check_trace_size(a, *parts.problem, first);

  std::vector<Observer*> observers;
  if (writer) observers.push_back(writer.get());
  SimulateOptions options = spec.options;
  options.interrupt = &interrupt_flag();
  std::string checkpoint_error;
  if (!a.checkpoint.empty()) {
    saved.every = a.checkpoint_every;
    options.checkpoint_every = a.checkpoint_every;
    // A checkpoint that cannot be written stops the run (the previous one stays intact).
    options.checkpoint = [&](const RunProgress& progress) {
      if (!checkpoint_error.empty()) return;
      saved.progress = progress;
      try {
        report::write_file_atomically(a.checkpoint, format_checkpoint(saved), "checkpoint file");
      } catch (const std::exception& e) {
        checkpoint_error = e.what();
        raise_interrupt();
      }
    };
  }
  const Result result =
      resuming ? resume(*parts.problem, *parts.stepper, *parts.disturbance, options,
                        saved.progress, observers)
               : simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0, options,
                          observers);
  const Summary& s = result.summary;
  std::cout << s.brief_report() << "\n";
  if (writer)
    std::cout << "  trace written to " << a.trace << " (" << writer->rows() << " rows from k = "
              << first << (s.status == RunStatus::Completed ? "" : ", stopped early") << ")\n";
  if (!checkpoint_error.empty()) {
    std::cerr << "tvsolve: error: " << checkpoint_error << "; the run stopped\n";
    exit_code = kExitOutputError;
    return;
  }
  if (s.status == RunStatus::Interrupted && !a.checkpoint.empty())
    std::cout << "  checkpoint written to " << a.checkpoint << "; continue with `tvsolve run "
              << "--resume " << a.checkpoint << "`\n";
  exit_code = exit_code_for(s.status);
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  RunSpec& spec = args->spec;
  CLI::App* cmd = app.add_subcommand("run", "one run of one stepper on one problem");
  cmd->add_option("--problem", spec.problem, "problem name (see `tvsolve list`)")->capture_default_str();
  cmd->add_option("--stepper", spec.stepper, "stepper name (see `tvsolve list`)")->capture_default_str();
  cmd->add_option("--backend", spec.backend, "pseudo-inverse backend (see `tvsolve list`)")
      ->capture_default_str();
  cmd->add_option("--dt", spec.options.dt, "sampling period Delta (s)")
      ->capture_default_str()
      ->check(finite_number());
  cmd->add_option("--t0", spec.options.t0, "first sample time")
      ->capture_default_str()
      ->check(finite_number());
  cmd->add_option("--tf", spec.options.tf, "samples k = 0, 1, ... while t_k < tf")
      ->capture_default_str()
      ->check(finite_number());
  cmd->add_option("--x0", args->x0, "initial state, comma-separated (default: the problem's)");
  cmd->add_option("--noise", spec.noise,
                  "disturbance spec, repeatable and summed, e.g. constant:200 (see `tvsolve list`)");
  cmd->add_option("--injection", args->injection,
                  "how noise enters the update: scaled (Delta*omega, default) | raw (omega)")
      ->capture_default_str();
  cmd->add_option("--seed", spec.seed, "seed of the random noise")
      ->capture_default_str()
      ->check(unsigned_integer());
  cmd->add_option("--window", args->window, "MSSRE window T0,T1 (default: second half of the run)");
  cmd->add_option("--trace", args->trace, "write the trace as CSV (k,t,residual per sample)");
  cmd->add_flag("--trace-state", args->trace_state, "also write x_k in the trace");
  cmd->add_option("--checkpoint", args->checkpoint,
                  "write the run's whole state to FILE every --checkpoint-every samples and when "
                  "interrupted");
  cmd->add_option("--checkpoint-every", args->checkpoint_every, "samples between checkpoints")
      ->capture_default_str();
  cmd->add_option("--resume", args->resume,
                  "continue the run a checkpoint FILE describes (no other description flag)");
  args->settings.add_to(*cmd, builtin_plugins());
  cmd->callback([args, cmd, &exit_code] { run(*args, *cmd, exit_code); });
}

}  // namespace tvsolve::cli
