#include "tvsolve/checkpoint.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/run_description.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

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
  c_snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

// %a: the exact bits of v (and "inf", "nan" for the non-finite).
std::string hex(double v) {
  char text[40];
  c_snprintf(text, sizeof text, "%a", v);
  return text;
}

// Bytes that could split or hide a record become %XX; the empty text is a lone "%".
std::string encode(const std::string& text) {
  if (text.empty()) return "%";
  std::string out;
  for (unsigned char c : text) {
    if (c <= 0x20 || c >= 0x7f || c == '%') {
      char code[4];
      c_snprintf(code, sizeof code, "%%%02X", c);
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
  // One field of the run's description: a record KEY VALUE…, a record per item for lists of
  // texts and settings, none for an unset field.
  void field(const RunField& f, const Experiment& e) {
    if (!f.given(e)) return;
    const FieldValue v = f.get(e);
    const char* k = f.key.c_str();
    switch (f.kind) {
      case FieldKind::Text: key(k).word(v.text).end(); break;
      case FieldKind::Real: key(k).number(v.real).end(); break;
      case FieldKind::Count: key(k).unsigned_integer(v.count).end(); break;
      case FieldKind::Flag: key(k).integer(v.flag ? 1 : 0).end(); break;
      case FieldKind::Reals:
        key(k).vector(Eigen::Map<const Eigen::VectorXd>(v.reals.data(),
                                                        static_cast<Eigen::Index>(v.reals.size())))
            .end();
        break;
      case FieldKind::Texts:
        for (const std::string& t : v.texts) key(k).word(t).end();
        break;
      case FieldKind::Settings:
        for (const auto& [name, value] : v.settings.entries()) key(k).word(name).word(value).end();
        break;
    }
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
    const double v = c_strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0') fail("'" + t + "' is not a number");
    return v;
  }
  // Every count through the one count parser (config.hpp), each bounded by what holds it.
  std::uint64_t unsigned_integer(std::size_t i,
                                 std::uint64_t most = std::numeric_limits<std::uint64_t>::max()) const {
    std::uint64_t v = 0;
    const std::string fault = count_fault(token(i), most, v);
    if (!fault.empty()) fail(fault);
    return v;
  }
  long count(std::size_t i) const {
    return static_cast<long>(unsigned_integer(i, std::numeric_limits<long>::max()));
  }
  // "N v1 … vN" from token `i` to the end of the line.
  Eigen::VectorXd vector(std::size_t i) const {
    const long n = count(i);
    if (static_cast<unsigned long long>(n) != tokens_.size() - i - 1)
      fail("declares " + token(i) + " values, holds " + std::to_string(tokens_.size() - i - 1));
    Eigen::VectorXd v(n);
    for (long j = 0; j < n; ++j) v[j] = number(i + 1 + static_cast<std::size_t>(j));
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

// One record of the run's description into `e`.
void read_field(const RunField& f, const Line& line, Experiment& e) {
  FieldValue v = f.get(e);  // lists and settings grow a record at a time
  switch (f.kind) {
    case FieldKind::Text: line.expect(1), v.text = line.word(1); break;
    case FieldKind::Real: line.expect(1), v.real = line.number(1); break;
    case FieldKind::Count: line.expect(1), v.count = line.unsigned_integer(1); break;
    case FieldKind::Flag: line.expect(1), v.flag = line.unsigned_integer(1, 1) != 0; break;
    case FieldKind::Reals: {
      const Eigen::VectorXd r = line.vector(1);
      v.reals.assign(r.data(), r.data() + r.size());
      break;
    }
    case FieldKind::Texts: line.expect(1), v.texts.push_back(line.word(1)); break;
    case FieldKind::Settings: {
      line.expect(2);
      const std::string name = line.word(1);
      if (v.settings.has(name)) line.fail("setting '" + name + "' given twice");
      v.settings.set(name, line.word(2));
      break;
    }
  }
  try {
    f.set(e, v);
  } catch (const std::invalid_argument& error) {
    line.fail(error.what());
  }
}

// A description's fields as a person reads them, (name, value), through the run's field list:
// a setting is "problem setting n", a list of noise terms "a + b", an unset field "default".
using Fields = std::vector<std::pair<std::string, std::string>>;
Fields fields(const RunSpec& s) {
  Experiment e;
  e.spec = s;
  Fields out;
  for (const RunField& f : run_fields()) {
    if (f.role != FieldRole::Description) continue;
    const FieldValue v = f.get(e);
    if (f.kind == FieldKind::Settings) {
      for (const auto& [key, value] : v.settings.entries())
        out.emplace_back(std::string(to_string(f.plugin)) + " setting " + key, value);
      continue;
    }
    std::string text;
    for (const std::string& t : field_text(f, v)) text += (text.empty() ? "" : " + ") + t;
    if (!f.given(e)) text = "default";
    if (f.kind == FieldKind::Texts && v.texts.empty()) text = "none";
    // A long list is shown by its size and hash: the line stays one line.
    if (f.kind == FieldKind::Reals && v.reals.size() > 8)
      text = std::to_string(v.reals.size()) + " values, hash " +
             hash_text(fnv1a(text.data(), text.size()));
    out.emplace_back(f.key, text);
  }
  return out;
}

}  // namespace

std::string checkpoint_end_line(const std::string& body) {
  return "end " + hash_text(fnv1a(body.data(), body.size())) + "\n";
}

std::string format_checkpoint(const Checkpoint& c) {
  const RunState& p = c.progress;
  Writer w;
  w.key("tvsolve-checkpoint").integer(kCheckpointVersion).end();
  w.key("# a run of `tvsolve run`; continue it with `tvsolve run --resume FILE`").end();
  Experiment e;
  e.spec = c.spec;
  for (const RunField& f : run_fields())
    if (f.role == FieldRole::Description) w.field(f, e);
  w.key("every").integer(c.every).end();
  w.key("next-sample").integer(p.next_sample).end();
  w.key("samples").integer(p.samples).end();
  w.key("window-samples").integer(p.window_samples).end();
  w.key("window-max").number(p.window_max).end();
  w.key("residual-scale").number(p.residual_scale).end();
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
  Experiment e;  // the description, read through the run's field list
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
      version = line.count(1);
      if (version != kCheckpointVersion)
        line.fail("version " + std::to_string(version) + " is not the version " +
                  std::to_string(kCheckpointVersion) + " this tvsolve reads");
      versioned = true;
      continue;
    }
    const RunField* field = find_run_field(key);
    if (field && field->role != FieldRole::Description) field = nullptr;
    const bool repeatable = key == "state-part" || key == "problem-part" ||
                            (field && (field->kind == FieldKind::Texts ||
                                       field->kind == FieldKind::Settings));
    if (!repeatable && !seen.insert(key).second) line.fail("given twice");
    if (field) {
      read_field(*field, line, e);
      continue;
    }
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
    if (key == "every")
      c.every = single(count);
    else if (key == "next-sample")
      p.next_sample = single(count);
    else if (key == "samples")
      p.samples = single(count);
    else if (key == "window-samples")
      p.window_samples = single(count);
    else if (key == "window-max")
      p.window_max = single(real);
    else if (key == "residual-scale")
      p.residual_scale = single(real);
    else if (key == "solver-iterations")
      p.solver_iterations = single(count);
    else if (key == "max-solver-iterations") {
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
  // A field that always has a value has its record; lists may have none.
  for (const RunField& f : run_fields())
    if (f.role == FieldRole::Description && f.kind != FieldKind::Texts &&
        f.kind != FieldKind::Settings && f.given(Experiment{}) && !seen.count(f.key))
      throw std::invalid_argument(origin + " lacks its '" + f.key + "' record");
  c.spec = e.spec;
  for (const char* required : {"every",
                               "next-sample",
                               "samples",
                               "window-samples",
                               "window-max",
                               "residual-scale",
                               "solver-iterations",
                               "update-seconds",
                               "wall-seconds",
                               "state-stepper",
                               "state-steps",
                               "state-x"})
    if (!seen.count(required))
      throw std::invalid_argument(origin + " lacks its '" + required + "' record");
  if (!seen.count("max-solver-iterations"))
    throw std::invalid_argument(origin + " lacks its 'max-solver-iterations' record");
  return c;
}

std::string description_text(const RunSpec& spec) {
  Checkpoint start;
  start.spec = spec;
  return format_checkpoint(start);
}

RunSpec parse_description(const std::string& text) {
  return parse_checkpoint(text, "the description").spec;
}

std::uint64_t description_hash(const RunSpec& spec) {
  const std::string text = description_text(spec);
  return fnv1a(text.data(), text.size());
}

std::string description_difference(const RunSpec& mine, const RunSpec& other) {
  if (description_text(mine) == description_text(other)) return "";
  const Fields ours = fields(mine), theirs = fields(other);
  const std::map<std::string, std::string> our(ours.begin(), ours.end()),
      their(theirs.begin(), theirs.end());
  const auto shown = [](const std::map<std::string, std::string>& side, const std::string& name) {
    const auto it = side.find(name);
    return it == side.end() ? std::string("unset") : "'" + it->second + "'";
  };
  for (const Fields* side : {&ours, &theirs})
    for (const auto& field : *side) {
      const std::string a = shown(our, field.first), b = shown(their, field.first);
      if (a != b) return field.first + " " + a + " vs " + b;
    }
  // Only what no field shows differs (cannot happen while the fields cover the text).
  return "description hash " + hash_text(description_hash(mine)) + " vs " +
         hash_text(description_hash(other));
}

}  // namespace tvsolve
