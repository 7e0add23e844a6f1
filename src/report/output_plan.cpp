#include "tvsolve/report/output_plan.hpp"

#include "tvsolve/report/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

namespace tvsolve::report {
namespace {

// One name for one file: `out/../t.csv` and `./t.csv` are the same file, and so are two
// names of an existing file through a symbolic link to its folder.
std::string same_file_key(const std::string& path) {
  std::error_code error;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, error);
  return error ? path : p.lexically_normal().string();
}

// A folder that exists or can be made: the path, where it exists, is a folder that can be
// written; where it does not, its nearest existing ancestor is (write_report makes the rest).
void check_output_folder(const std::string& role, const std::string& path) {
  const std::string name = role + " '" + path + "'";
  std::filesystem::path at = path;
  for (bool asked = true;; asked = false) {
    struct stat st {};
    if (::stat(at.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode))
        throw UnusableOutputPath(asked ? name + " is not a folder"
                                       : name + ": '" + at.string() + "' is not a folder");
      if (::access(at.c_str(), W_OK | X_OK) != 0)
        throw UnusableOutputPath(
            asked ? name + ": cannot write in it: " + std::strerror(errno)
                  : name + ": cannot make it in '" + at.string() + "': " + std::strerror(errno));
      return;
    }
    if ((errno != ENOENT && errno != ENOTDIR) || at == ".")
      throw UnusableOutputPath(name + ": " + std::strerror(errno));
    const std::filesystem::path up = at.parent_path();
    at = up.empty() || up == at ? std::filesystem::path(".") : up;
  }
}

}  // namespace

OutputPlan& OutputPlan::folder(const std::string& role, const std::string& path) {
  if (path.empty()) throw UnusableOutputPath(role + ": the path is empty");
  outputs_.push_back({role, path, true, true});
  return *this;
}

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
    if (out.folder)
      check_output_folder(out.role, out.path);
    else if (out.probe)
      check_output_path(out.path, out.role);
}

}  // namespace tvsolve::report
