#include "tvsolve/report/csv_trace.hpp"

#include <cstdio>

namespace tvsolve {
namespace {

// "%.17g": what an ostream with precision 17 writes, without its locale and state.
void append(std::string& line, double v) {
  char text[32];
  const int n = std::snprintf(text, sizeof text, "%.17g", v);
  line.append(text, static_cast<std::size_t>(n));
}

}  // namespace

CsvTraceWriter::CsvTraceWriter(std::string path, bool with_state)
    : file_(std::make_unique<report::OutputFile>(std::move(path), "trace file")),
      with_state_(with_state) {}

CsvTraceWriter::~CsvTraceWriter() = default;

void CsvTraceWriter::on_start(const Problem& problem, const SimulateOptions&) {
  line_ = "k,t,residual";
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

}  // namespace tvsolve
