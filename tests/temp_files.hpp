// The temporaries report::OutputFile leaves beside a target when it fails to
// clean up: `.NAME.tmp-PID-N` in the target's folder (src/report/output_file.cpp),
// so a test lists the folder rather than probing one fixed name.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tvsolve_test {

// The names in `path`'s folder that are temporaries of `path`.
inline std::vector<std::string> temporaries_of(const std::string& path) {
  const std::filesystem::path target(path);
  std::string base = target.filename().string();
  if (base.size() > 180) base.resize(180);  // OutputFile cuts the name there (NAME_MAX)
  const std::string prefix = "." + base + ".tmp";
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0) found.push_back(name);
  }
  return found;
}

}  // namespace tvsolve_test
