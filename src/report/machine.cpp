#include "tvsolve/report/machine.hpp"

#include "tvsolve/version.hpp"

#include <fstream>
#include <thread>

namespace tvsolve::report {

std::string machine_text() {
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  return cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " threads, " +
         "g++ " __VERSION__ ", flags `" + build_info().compile_flags + "`";
}

}  // namespace tvsolve::report
