#include "tvsolve/report/output_plan.hpp"

#include "tvsolve/report/output_file.hpp"

#include <filesystem>
#include <stdexcept>

namespace tvsolve::report {
namespace {

// One name for one file: `out/../t.csv` and `./t.csv` are the same file, and so are two
// names of an existing file through a symbolic link to its folder.
std::string same_file_key(const std::string& path) {
  std::error_code error;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, error);
  return error ? path : p.lexically_normal().string();
}

}  // namespace

OutputPlan& OutputPlan::output(const std::string& role, const std::string& path,
                               bool opened_at_once) {
  if (!path.empty()) outputs_.push_back({role, path, !opened_at_once});
  return *this;
}

OutputPlan& OutputPlan::input(const std::string& role, const std::string& path) {
  if (!path.empty()) inputs_.push_back({role, path, false});
  return *this;
}

void OutputPlan::check() const {
  for (std::size_t i = 0; i < outputs_.size(); ++i) {
    const Entry& out = outputs_[i];
    const std::string key = same_file_key(out.path);
    for (std::size_t j = 0; j < i; ++j)
      if (same_file_key(outputs_[j].path) == key)
        throw std::invalid_argument(outputs_[j].role + " and " + out.role + " name the same file '" +
                                    out.path + "': give each output a file of its own");
    for (const Entry& in : inputs_)
      if (same_file_key(in.path) == key)
        throw std::invalid_argument(out.role + " '" + out.path + "' would replace " + in.role +
                                    ", which the command reads: give the output another file");
  }
  for (const Entry& out : outputs_)
    if (out.probe) check_output_path(out.path, out.role);
}

}  // namespace tvsolve::report
