#include "tvsolve/checkpoint.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <stdexcept>

namespace tvsolve {
namespace {

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hash_text(std::uint64_t h) {
  char text[20];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// %a: the exact bits of v (and "inf", "nan" for the non-finite).
std::string hex(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", v);
  return text;
}

// Bytes that could split or hide a record become %XX; the empty text is a lone "%".
std::string encode(const std::string& text) {
  if (text.empty()) return "%";
  std::string out;
  for (unsigned char c : text) {
    if (c <= 0x20 || c >= 0x7f || c == '%') {
      char code[4];
      std::snprintf(code, sizeof code, "%%%02X", c);
      out += code;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

class Writer {
 public:
  Writer& key(const char* k) {
    text_ += k;
    return *this;
  }
  Writer& word(const std::string& w) {
    text_ += ' ';
    text_ += encode(w);
    return *this;
  }
  Writer& number(double v) {
    text_ += ' ';
    text_ += hex(v);
    return *this;
  }
  Writer& unsigned_integer(unsigned long long v) {
    text_ += ' ';
    text_ += std::to_string(v);
    return *this;
  }
  Writer& integer(long long v) {
    text_ += ' ';
    text_ += std::to_string(v);
    return *this;
  }
  Writer& vector(const Eigen::VectorXd& v) {
    integer(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) number(v[i]);
    return *this;
  }
  void end() { text_ += '\n'; }
  void settings(const char* k, const Config& config) {
    for (const auto& [name, value] : config.entries()) key(k).word(name).word(value).end();
  }
  std::string finish() { return text_ + checkpoint_end_line(text_); }

 private:
  std::string text_;
};

// One record being read: its tokens, and errors that name the line.
class Line {
 public:
  Line(std::vector<std::string> tokens, int number, const std::string& origin)
      : tokens_(std::move(tokens)), number_(number), origin_(origin) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument(origin_ + " line " + std::to_string(number_) + " (" + tokens_[0] +
                                "): " + why);
  }
  const std::string& key() const { return tokens_[0]; }
  void expect(std::size_t values) const {
    if (tokens_.size() != values + 1)
      fail("expected " + std::to_string(values) + " value(s), got " +
           std::to_string(tokens_.size() - 1));
  }
  std::string word(std::size_t i) const {
    const std::string& t = token(i);
    if (t == "%") return "";
    std::string out;
    for (std::size_t j = 0; j < t.size(); ++j) {
      if (t[j] != '%') {
        out += t[j];
        continue;
      }
      if (j + 2 >= t.size()) fail("a cut-off %-escape in '" + t + "'");
      const int hi = hex_digit(t[j + 1]), lo = hex_digit(t[j + 2]);
      if (hi < 0 || lo < 0) fail("a malformed %-escape in '" + t + "'");
      out += static_cast<char>(hi * 16 + lo);
      j += 2;
    }
    return out;
  }
  double number(std::size_t i) const {
    const std::string& t = token(i);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') fail("'" + t + "' is not a number");
    return v;
  }
  long long integer(std::size_t i) const {
    const std::string& t = token(i);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != '\0' || errno == ERANGE) fail("'" + t + "' is not an integer");
    return v;
  }
  long count(std::size_t i) const {
    const long long v = integer(i);
    if (v < 0) fail("the count " + std::to_string(v) + " is negative");
    return static_cast<long>(v);
  }
  std::uint64_t unsigned_integer(std::size_t i) const {
    const std::string& t = token(i);
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(t.c_str(), &end, 10);
    if (t.empty() || t[0] == '-' || end == t.c_str() || *end != '\0' || errno == ERANGE)
      fail("'" + t + "' is not an unsigned 64-bit integer");
    return v;
  }
  // "N v1 … vN" from token `i` to the end of the line.
  Eigen::VectorXd vector(std::size_t i) const {
    const long long n = integer(i);
    if (n < 0 || static_cast<unsigned long long>(n) != tokens_.size() - i - 1)
      fail("declares " + token(i) + " values, holds " + std::to_string(tokens_.size() - i - 1));
    Eigen::VectorXd v(n);
    for (long long j = 0; j < n; ++j) v[j] = number(i + 1 + static_cast<std::size_t>(j));
    return v;
  }

 private:
  const std::string& token(std::size_t i) const {
    if (i >= tokens_.size()) fail("missing value " + std::to_string(i));
    return tokens_[i];
  }
  static int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  }
  std::vector<std::string> tokens_;
  int number_;
  const std::string& origin_;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> tokens;
  std::size_t start = 0;
  while (true) {
    const std::size_t space = line.find(' ', start);
    tokens.push_back(
        line.substr(start, space == std::string::npos ? std::string::npos : space - start));
    if (space == std::string::npos) return tokens;
    start = space + 1;
  }
}

}  // namespace

std::string checkpoint_end_line(const std::string& body) {
  return "end " + hash_text(fnv1a(body.data(), body.size())) + "\n";
}

std::string format_checkpoint(const Checkpoint& c) {
  const RunSpec& spec = c.spec;
  const SimulateOptions& o = spec.options;
  const RunState& p = c.progress;
  Writer w;
  w.key("tvsolve-checkpoint").integer(kCheckpointVersion).end();
  w.key("# a run of `tvsolve run`; continue it with `tvsolve run --resume FILE`").end();
  w.key("problem").word(spec.problem).end();
  w.settings("problem-setting", spec.problem_settings);
  w.key("stepper").word(spec.stepper).end();
  w.settings("stepper-setting", spec.gains);
  w.key("backend").word(spec.backend).end();
  w.settings("backend-setting", spec.backend_settings);
  for (const std::string& noise : spec.noise) w.key("noise").word(noise).end();
  w.key("seed").unsigned_integer(spec.seed).end();
  w.key("t0").number(o.t0).end();
  w.key("tf").number(o.tf).end();
  w.key("dt").number(o.dt).end();
  w.key("injection").word(to_string(o.injection)).end();
  if (o.window_set) w.key("window").number(o.window.t_begin).number(o.window.t_end).end();
  w.key("divergence-threshold").number(o.divergence_threshold).end();
  if (!spec.x0.empty())
    w.key("x0")
        .vector(Eigen::Map<const Eigen::VectorXd>(spec.x0.data(),
                                                  static_cast<Eigen::Index>(spec.x0.size())))
        .end();
  w.key("every").integer(c.every).end();
  w.key("next-sample").integer(p.next_sample).end();
  w.key("samples").integer(p.samples).end();
  w.key("window-samples").integer(p.window_samples).end();
  w.key("window-max").number(p.window_max).end();
  w.key("solver-iterations").integer(p.solver_iterations).end();
  w.key("max-solver-iterations").integer(p.max_solver_iterations).end();
  w.key("update-seconds").number(p.update_seconds).end();
  w.key("wall-seconds").number(p.wall_seconds).end();
  w.key("state-stepper").word(p.stepper.stepper).end();
  w.key("state-steps").integer(p.stepper.steps).end();
  w.key("state-x").vector(p.stepper.x).end();
  for (const auto& [name, v] : p.stepper.parts) w.key("state-part").word(name).vector(v).end();
  for (const auto& [name, v] : p.problem_state) w.key("problem-part").word(name).vector(v).end();
  return w.finish();
}

Checkpoint parse_checkpoint(const std::string& text, const std::string& origin) {
  // The last line is "end HASH", the hash of every byte before it.
  if (text.size() < 2 || text.back() != '\n')
    throw std::invalid_argument(origin + " is empty or cut off (no final newline)");
  const std::size_t end_line = text.rfind('\n', text.size() - 2);
  const std::size_t end_start = end_line == std::string::npos ? 0 : end_line + 1;
  const std::string last = text.substr(end_start, text.size() - 1 - end_start);
  if (last.rfind("end ", 0) != 0)
    throw std::invalid_argument(
        origin + " is cut off or not a checkpoint (its last line is not 'end HASH')");
  if (last.substr(4) != hash_text(fnv1a(text.data(), end_start)))
    throw std::invalid_argument(origin + " is damaged: its content does not match its hash");

  Checkpoint c;
  RunSpec& spec = c.spec;
  SimulateOptions& o = spec.options;
  RunState& p = c.progress;
  std::set<std::string> seen;
  bool versioned = false;
  long long version = 0;
  int number = 0;
  for (std::size_t start = 0; start < end_start;) {
    const std::size_t newline = text.find('\n', start);
    const std::string raw = text.substr(start, newline - start);
    start = newline + 1;
    ++number;
    if (!raw.empty() && raw[0] == '#') continue;
    const Line line(split(raw), number, origin);
    const std::string& key = line.key();
    if (!versioned) {
      if (key != "tvsolve-checkpoint") line.fail("not a tvsolve checkpoint");
      line.expect(1);
      version = line.integer(1);
      if (version < kOldestCheckpointVersion || version > kCheckpointVersion)
        line.fail("version " + std::to_string(version) + " is not a version this tvsolve reads (" +
                  std::to_string(kOldestCheckpointVersion) + " to " +
                  std::to_string(kCheckpointVersion) + ")");
      versioned = true;
      continue;
    }
    const bool repeatable = key == "problem-setting" || key == "stepper-setting" ||
                            key == "backend-setting" || key == "noise" || key == "state-part" ||
                            key == "problem-part";
    if (!repeatable && !seen.insert(key).second) line.fail("given twice");
    auto setting = [&line](Config& config) {
      line.expect(2);
      const std::string name = line.word(1);
      if (config.has(name)) line.fail("setting '" + name + "' given twice");
      config.set(name, line.word(2));
    };
    auto part = [&line](std::map<std::string, Eigen::VectorXd>& parts) {
      const std::string name = line.word(1);
      if (parts.count(name)) line.fail("part '" + name + "' given twice");
      parts[name] = line.vector(2);
    };
    auto single = [&line](auto read) {
      line.expect(1);
      return read(1);
    };
    const auto word = [&line](std::size_t i) { return line.word(i); };
    const auto real = [&line](std::size_t i) { return line.number(i); };
    const auto count = [&line](std::size_t i) { return line.count(i); };
    if (key == "problem")
      spec.problem = single(word);
    else if (key == "problem-setting")
      setting(spec.problem_settings);
    else if (key == "stepper")
      spec.stepper = single(word);
    else if (key == "stepper-setting")
      setting(spec.gains);
    else if (key == "backend")
      spec.backend = single(word);
    else if (key == "backend-setting")
      setting(spec.backend_settings);
    else if (key == "noise")
      spec.noise.push_back(single(word));
    else if (key == "seed")
      spec.seed = single([&line](std::size_t i) { return line.unsigned_integer(i); });
    else if (key == "t0")
      o.t0 = single(real);
    else if (key == "tf")
      o.tf = single(real);
    else if (key == "dt")
      o.dt = single(real);
    else if (key == "injection") {
      try {
        o.injection = parse_noise_injection(single(word));
      } catch (const std::invalid_argument& e) {
        line.fail(e.what());
      }
    } else if (key == "window") {
      line.expect(2);
      o.window_set = true;
      o.window = Window{line.number(1), line.number(2)};
    } else if (key == "divergence-threshold")
      o.divergence_threshold = single(real);
    else if (key == "x0") {
      const Eigen::VectorXd x0 = line.vector(1);
      spec.x0.assign(x0.data(), x0.data() + x0.size());
    } else if (key == "every")
      c.every = single(count);
    else if (key == "next-sample")
      p.next_sample = single(count);
    else if (key == "samples")
      p.samples = single(count);
    else if (key == "window-samples")
      p.window_samples = single(count);
    else if (key == "window-max")
      p.window_max = single(real);
    else if (key == "solver-iterations")
      p.solver_iterations = single(count);
    else if (key == "max-solver-iterations" && version >= 2) {
      const long most = single(count);
      if (most > std::numeric_limits<int>::max())  // Summary::max_solver_iterations is an int
        line.fail("the count " + std::to_string(most) + " is too large");
      p.max_solver_iterations = static_cast<int>(most);
    } else if (key == "update-seconds")
      p.update_seconds = single(real);
    else if (key == "wall-seconds")
      p.wall_seconds = single(real);
    else if (key == "state-stepper")
      p.stepper.stepper = single(word);
    else if (key == "state-steps")
      p.stepper.steps = single(count);
    else if (key == "state-x")
      p.stepper.x = line.vector(1);
    else if (key == "state-part")
      part(p.stepper.parts);
    else if (key == "problem-part")
      part(p.problem_state);
    else
      line.fail("unknown record");
  }
  if (!versioned) throw std::invalid_argument(origin + " holds no 'tvsolve-checkpoint' line");
  for (const char* required : {"problem",
                               "stepper",
                               "backend",
                               "seed",
                               "t0",
                               "tf",
                               "dt",
                               "injection",
                               "divergence-threshold",
                               "every",
                               "next-sample",
                               "samples",
                               "window-samples",
                               "window-max",
                               "solver-iterations",
                               "update-seconds",
                               "wall-seconds",
                               "state-stepper",
                               "state-steps",
                               "state-x"})
    if (!seen.count(required))
      throw std::invalid_argument(origin + " lacks its '" + required + "' record");
  if (version >= 2 && !seen.count("max-solver-iterations"))
    throw std::invalid_argument(origin + " lacks its 'max-solver-iterations' record");
  // Version 1 saved no maximum; without iterative solves it is 0, otherwise it is lost.
  if (version == 1 && p.solver_iterations > 0)
    throw std::invalid_argument(
        origin + " is a version-1 checkpoint of a run with iterative solves: it lacks the most "
                 "iterations in one update, so the resumed run's summary could not be the "
                 "uninterrupted run's (rerun it from the start)");
  return c;
}

}  // namespace tvsolve
