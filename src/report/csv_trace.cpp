#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/output_file.hpp"
#include "tvsolve/work_budget.hpp"

#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace tvsolve {
namespace {

// "%.17g": what an ostream with precision 17 writes, without its locale and state.
void append(std::string& line, double v) {
  char text[32];
  const int n = c_snprintf(text, sizeof text, "%.17g", v);
  line.append(text, static_cast<std::size_t>(n));
}

}  // namespace

CsvTraceWriter::CsvTraceWriter(std::string path, bool with_state)
    : file_(std::make_unique<report::OutputFile>(std::move(path), "trace file")),
      with_state_(with_state) {}

CsvTraceWriter::~CsvTraceWriter() = default;

void CsvTraceWriter::check_state_columns(long unknowns) {
  if (unknowns > kMaxStateColumns)
    throw std::invalid_argument("trace-state writes the " + std::to_string(unknowns) +
                                " entries of x_k on every row (about " +
                                std::to_string(unknowns * 24 / 1000000) +
                                " MB a row); the limit is " + std::to_string(kMaxStateColumns) +
                                " unknowns");
}

void CsvTraceWriter::on_start(const Problem& problem, const SimulateOptions&) {
  if (with_state_) check_state_columns(problem.cols());
  line_ = "k,t,residual,iterations";
  parts_ = problem.residual_parts();
  problem_ = parts_.empty() ? nullptr : &problem;
  if (problem_ != nullptr) prepare_evaluation(problem, eval_);
  for (const ResidualPart& part : parts_) line_ += "," + part.name;
  if (with_state_)
    for (int i = 0; i < problem.cols(); ++i) line_ += ",x" + std::to_string(i);
  line_ += '\n';
  file_->write(line_);
}

void CsvTraceWriter::on_sample(const Sample& sample, const Eigen::VectorXd& x_k) {
  line_ = std::to_string(sample.k);
  line_ += ',';
  append(line_, sample.t);
  line_ += ',';
  append(line_, sample.residual);
  line_ += ',';
  line_ += std::to_string(sample.iterations);
  if (problem_ != nullptr) {
    eval_.failed = false;
    problem_->evaluate(x_k, sample.t, EvalRequest{}, eval_);
    for (const ResidualPart& part : parts_) {
      line_ += ',';
      append(line_, eval_.failed ? std::numeric_limits<double>::quiet_NaN()
                                 : eval_.f.segment(part.first, part.count).norm());
    }
  }
  if (with_state_)
    for (Eigen::Index i = 0; i < x_k.size(); ++i) {
      line_ += ',';
      append(line_, x_k[i]);
    }
  line_ += '\n';
  file_->write(line_);
  ++rows_;
}

void CsvTraceWriter::on_finish(const Summary&) { file_->commit(); }

void check_trace_size(const RunOutputs& out, const SimulateOptions& options,
                      const Problem& problem, long first) {
  if (first < 0 || first > options.sample_count())  // a forged start: no row count to estimate
    throw std::invalid_argument("trace: the run continues at sample " + std::to_string(first) +
                                ", outside its " + std::to_string(options.sample_count()) +
                                " samples");
  const long rows = options.sample_count() - first;
  const long columns = 4 + static_cast<long>(problem.residual_parts().size()) +
                      (out.trace_state ? problem.cols() : 0);
  WorkEstimate trace;
  trace.samples_per_run = static_cast<double>(rows);
  trace.output_bytes = static_cast<double>(rows) * CsvTraceWriter::row_bytes(columns);
  check_work_budget("trace (" + format_number(static_cast<double>(rows)) + " rows of " +
                        std::to_string(columns) + " columns)",
                    trace);
  const double free = report::free_bytes_beside(out.trace);
  if (free >= 0 && trace.output_bytes > free)
    throw std::invalid_argument("trace '" + out.trace + "' would take about " +
                                format_bytes(trace.output_bytes) + " (" +
                                format_number(static_cast<double>(rows)) + " rows of " +
                                std::to_string(columns) + " columns); its folder has " +
                                format_bytes(free) + " free");
}

}  // namespace tvsolve
