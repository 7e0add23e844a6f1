#include "tvsolve/report/csv_trace.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace tvsolve {

CsvTraceWriter::CsvTraceWriter(std::string path, bool with_state)
    : path_(std::move(path)), tmp_path_(path_ + ".tmp"), with_state_(with_state) {
  out_.open(tmp_path_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write trace file '" + tmp_path_ + "'");
  out_.precision(17);
}

CsvTraceWriter::~CsvTraceWriter() {
  if (!finished_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
}

void CsvTraceWriter::check_state_columns(long unknowns) {
  if (unknowns > kMaxStateColumns)
    throw std::invalid_argument("--trace-state writes the " + std::to_string(unknowns) +
                                " entries of x_k on every row (about " +
                                std::to_string(unknowns * 24 / 1000000) +
                                " MB a row); the limit is " + std::to_string(kMaxStateColumns) +
                                " unknowns");
}

void CsvTraceWriter::on_start(const Problem& problem, const SimulateOptions&) {
  if (with_state_) check_state_columns(problem.cols());
  out_ << "k,t,residual,iterations";
  if (with_state_)
    for (int i = 0; i < problem.cols(); ++i) out_ << ",x" << i;
  out_ << '\n';
}

void CsvTraceWriter::on_sample(const Sample& sample, const Eigen::VectorXd& x_k) {
  out_ << sample.k << ',' << sample.t << ',' << sample.residual << ',' << sample.iterations;
  if (with_state_)
    for (Eigen::Index i = 0; i < x_k.size(); ++i) out_ << ',' << x_k[i];
  out_ << '\n';
}

void CsvTraceWriter::on_finish(const Summary&) {
  out_.close();
  if (!out_ || std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_path_.c_str());
    finished_ = true;
    throw std::runtime_error("cannot finish trace file '" + path_ + "'");
  }
  finished_ = true;
}

}  // namespace tvsolve
