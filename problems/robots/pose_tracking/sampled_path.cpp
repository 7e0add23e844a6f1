// A path given as samples (a CSV file): linear in position, geodesic in orientation.
#include "tvsolve/config.hpp"
#include "tvsolve/input_file.hpp"
#include "tvsolve/problems/pose_tracking.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace tvsolve {

SampledPath::SampledPath(std::string name, std::vector<Row> rows, bool has_orientation)
    : name_(std::move(name)), rows_(std::move(rows)), has_orientation_(has_orientation) {
  if (rows_.size() < 2)
    throw std::invalid_argument(name_ + ": a sampled path needs at least 2 rows, got " +
                                std::to_string(rows_.size()));
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    Row& r = rows_[i];
    const std::string row = name_ + ": row " + std::to_string(i + 1);
    if (!std::isfinite(r.t) || !r.position.allFinite() || !r.orientation.coeffs().allFinite())
      throw std::invalid_argument(row + " is not finite");
    if (i > 0 && !(r.t > rows_[i - 1].t))
      throw std::invalid_argument(row + ": t = " + format_number(r.t) +
                                  " does not increase (times must increase strictly)");
    const double norm = r.orientation.norm();
    if (!(norm > 1e-9)) throw std::invalid_argument(row + ": the quaternion is zero");
    r.orientation.coeffs() /= norm;
  }
  for (std::size_t i = 0; i + 1 < rows_.size(); ++i)
    turn_.push_back(rotation_log((rows_[i + 1].orientation * rows_[i].orientation.conjugate())
                                     .toRotationMatrix()));
}

long SampledPath::interval(double t, double& s) const {
  const long last = static_cast<long>(rows_.size()) - 1;
  if (!(t >= rows_.front().t)) {
    s = 0.0;
    return -1;
  }
  if (t >= rows_.back().t) {
    s = 0.0;
    return last;
  }
  const auto after = std::upper_bound(rows_.begin(), rows_.end(), t,
                                      [](double v, const Row& r) { return v < r.t; });
  const long i = static_cast<long>(after - rows_.begin()) - 1;
  const Row& a = rows_[static_cast<std::size_t>(i)];
  s = (t - a.t) / (rows_[static_cast<std::size_t>(i) + 1].t - a.t);
  return i;
}

Eigen::Vector3d SampledPath::position(double t) const {
  double s = 0.0;
  const long i = interval(t, s);
  if (i < 0) return rows_.front().position;
  const Row& a = rows_[static_cast<std::size_t>(i)];
  if (i + 1 == static_cast<long>(rows_.size())) return a.position;
  return a.position + s * (rows_[static_cast<std::size_t>(i) + 1].position - a.position);
}

Eigen::Vector3d SampledPath::velocity(double t) const {
  double s = 0.0;
  const long i = interval(t, s);
  if (i < 0 || i + 1 == static_cast<long>(rows_.size())) return Eigen::Vector3d::Zero();
  const Row& a = rows_[static_cast<std::size_t>(i)];
  const Row& b = rows_[static_cast<std::size_t>(i) + 1];
  return (b.position - a.position) / (b.t - a.t);
}

Eigen::Matrix3d SampledPath::orientation(double t) const {
  double s = 0.0;
  const long i = interval(t, s);
  if (i < 0) return rows_.front().orientation.toRotationMatrix();
  const Row& a = rows_[static_cast<std::size_t>(i)];
  if (i + 1 == static_cast<long>(rows_.size())) return a.orientation.toRotationMatrix();
  const Eigen::Vector3d step = s * turn_[static_cast<std::size_t>(i)];
  const double angle = step.norm();
  const Eigen::Matrix3d turn =
      angle > 0.0 ? Eigen::AngleAxisd(angle, step / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
  return turn * a.orientation.toRotationMatrix();
}

Eigen::Vector3d SampledPath::angular_velocity(double t) const {
  double s = 0.0;
  const long i = interval(t, s);
  if (i < 0 || i + 1 == static_cast<long>(rows_.size())) return Eigen::Vector3d::Zero();
  const Row& a = rows_[static_cast<std::size_t>(i)];
  return turn_[static_cast<std::size_t>(i)] / (rows_[static_cast<std::size_t>(i) + 1].t - a.t);
}

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',')
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

}  // namespace

std::shared_ptr<const SampledPath> read_csv_path(const std::string& file) {
  const std::string text = read_file(file, kMaxPathBytes, "path file");
  std::vector<SampledPath::Row> rows;
  long width = 0;
  std::size_t begin = 0;
  long line_number = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = file + ":" + std::to_string(line_number);
    const std::vector<std::string> fields = split_fields(line);
    // A first line that starts with a letter is the header ("t,x,y,z,...").
    if (rows.empty() && width == 0) {
      const std::size_t first = fields[0].find_first_not_of(" \t");
      if (first != std::string::npos && std::isalpha(static_cast<unsigned char>(fields[0][first]))) {
        width = -1;  // header seen; width from the first data row
        continue;
      }
    }
    const long n = static_cast<long>(fields.size());
    if (n != 4 && n != 8)
      throw std::invalid_argument(where + ": expected 4 columns (t,x,y,z) or 8 "
                                  "(t,x,y,z,qw,qx,qy,qz), got " + std::to_string(n));
    if (width > 0 && n != width)
      throw std::invalid_argument(where + ": " + std::to_string(n) + " columns, earlier rows had " +
                                  std::to_string(width));
    width = n;
    double v[8] = {0, 0, 0, 0, 1, 0, 0, 0};
    for (long k = 0; k < n; ++k)
      v[k] = parse_double(fields[static_cast<std::size_t>(k)], where + " column " + std::to_string(k + 1));
    SampledPath::Row row;
    row.t = v[0];
    row.position = Eigen::Vector3d(v[1], v[2], v[3]);
    row.orientation = Eigen::Quaterniond(v[4], v[5], v[6], v[7]);
    rows.push_back(row);
  }
  return std::make_shared<const SampledPath>("csv:" + file, std::move(rows), width == 8);
}

}  // namespace tvsolve
