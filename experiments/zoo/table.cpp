#include "table.hpp"

#include "tvsolve/c_locale.hpp"
#include "tvsolve/experiments/study.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tvsolve::experiments::zoo {
namespace {

const char* const kHeader =
    "part,problem,label,stepper,dt,noise,mssre,actpu_s,status,samples,end_t,end_lambda";

void write_row(TextStream& csv, const std::string& part, const ZooProblem& p, const Method& m,
               double dt, const std::string& noise, const ZooCell& c) {
  csv << part << ',' << p.key << ',' << m.label << ',' << m.stepper << ',' << dt << ',' << noise
      << ',' << c.summary.mssre << ',' << c.summary.actpu << ',' << to_string(c.summary.status)
      << ',' << c.summary.samples << ',' << c.end_t << ',' << c.end_lambda << '\n';
}

double number(const std::string& field, const std::string& line) {
  if (field == "nan" || field == "-nan") return std::nan("");
  std::istringstream in(field);
  in.imbue(std::locale::classic());
  double v = 0;
  in >> v;
  if (in.fail()) throw std::invalid_argument("zoo CSV: '" + field + "' is no number in: " + line);
  return v;
}

}  // namespace

std::string csv_of(const ZooResults& r) {
  const ZooOptions& o = r.options;
  TextStream csv;
  csv.precision(10);
  csv << kHeader << '\n';
  for (std::size_t p = 0; p < o.problems.size(); ++p)
    for (std::size_t s = 0; s < o.methods.size(); ++s) {
      for (std::size_t d = 0; d < o.dts.size(); ++d)
        for (std::size_t w = 0; w < o.noises.size(); ++w)
          write_row(csv, "cell", o.problems[p], o.methods[s], o.dts[d], o.noises[w].key,
                    r.cells[p][d][s][w]);
      for (std::size_t l = 0; l < o.ladder.size(); ++l)
        write_row(csv, "ladder", o.problems[p], o.methods[s], o.ladder[l], "zero",
                  r.ladder[p][s][l]);
    }
  return csv.str();
}

Table read_csv(const std::string& csv) {
  Table t;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  if (line != kHeader) throw std::invalid_argument("zoo CSV: unexpected header: " + line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      f.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (f.size() != 12) throw std::invalid_argument("zoo CSV: not 12 fields: " + line);
    Row r;
    r.part = f[0], r.problem = f[1], r.label = f[2], r.stepper = f[3];
    r.dt = number(f[4], line);
    r.noise = f[5];
    r.mssre = number(f[6], line);
    r.actpu = number(f[7], line);
    r.status = f[8];
    r.samples = static_cast<long>(number(f[9], line));
    r.end_t = number(f[10], line);
    r.end_lambda = number(f[11], line);
    t.rows.push_back(r);
  }
  return t;
}

const Row& Table::cell(const std::string& problem, double dt, const std::string& label,
                       const std::string& noise) const {
  for (const Row& r : rows)
    if (r.part == "cell" && r.problem == problem && r.dt == dt && r.label == label &&
        r.noise == noise)
      return r;
  TextStream s;
  s << "zoo CSV: no cell " << problem << ", dt " << dt << ", " << label << ", " << noise;
  throw std::out_of_range(s.str());
}

std::vector<Row> Table::zero_noise(const std::string& problem, const std::string& label) const {
  std::vector<Row> out;
  for (const Row& r : rows)
    if (r.problem == problem && r.label == label && r.noise == "zero") out.push_back(r);
  std::sort(out.begin(), out.end(), [](const Row& a, const Row& b) { return a.dt > b.dt; });
  return out;
}

double fitted_order(const Table& t, const std::string& problem, const std::string& label) {
  std::vector<double> x, y;
  for (const Row& r : t.zero_noise(problem, label))
    if (r.status == "completed" || r.status == "fold") x.push_back(r.dt), y.push_back(r.mssre);
  return fit_log_log(x, y).slope;
}

double two_step_order(const Table& t, const std::string& problem, const std::string& label,
                      double coarse, double fine) {
  return measured_order(coarse, t.cell(problem, coarse, label, "zero").mssre, fine,
                        t.cell(problem, fine, label, "zero").mssre);
}

bool rejects_constant(const Table& t, const std::string& problem, const std::string& label,
                      double dt) {
  const double zero = t.cell(problem, dt, label, "zero").mssre;
  const double constant = t.cell(problem, dt, label, "constant").mssre;
  return constant <= kRejectRatio * zero + kRejectFloor;
}

double theory_order(const std::string& label) {
  if (label == "NRI") return 1;
  if (label == "ZNN" || label == "MNI" || label == "NSN") return 2;
  if (label == "ZDT") return 3;
  return std::nan("");
}

bool theory_rejects(const std::string& label) { return label == "MNI" || label == "NSN"; }

}  // namespace tvsolve::experiments::zoo
