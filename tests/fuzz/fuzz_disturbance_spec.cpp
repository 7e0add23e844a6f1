// The disturbance spec parser (Plugins::disturbance, disturbance_sum): any text
// is refused with std::invalid_argument or makes a model that evaluates; a
// single model's describe() reads back to a model with the same values.
#include "fuzz_support.hpp"

#include "tvsolve/builtin.hpp"

#include <stdexcept>
#include <vector>

using namespace tvsolve;
using tvsolve_fuzz::violated;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> specs;  // one spec a line, as repeated --noise flags
  std::size_t start = 0;
  while (specs.size() < 8) {
    const std::size_t end = text.find('\n', start);
    specs.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  const Plugins& plugins = builtin_plugins();
  std::unique_ptr<Disturbance> model;
  try {
    model = plugins.disturbance_sum(specs, 7);
  } catch (const std::invalid_argument&) {
    return 0;  // refused: the documented answer to bad text
  }
  const long ks[] = {0, 1, 12345, 1L << 40};
  Eigen::VectorXd omega(3), again(3);
  for (long k : ks) model->evaluate(k, 0.01 * static_cast<double>(k), omega);
  if (specs.size() != 1) return 0;
  std::unique_ptr<Disturbance> reread;
  try {
    reread = plugins.disturbance(model->describe(), 7);
  } catch (const std::invalid_argument& e) {
    violated("describe() '" + model->describe() + "' of '" + specs[0] +
             "' does not read back: " + e.what());
  }
  for (long k : ks) {
    const double t = 0.01 * static_cast<double>(k);
    model->evaluate(k, t, omega);
    reread->evaluate(k, t, again);
    for (int i = 0; i < 3; ++i)
      if (!tvsolve_fuzz::same_bits(omega[i], again[i]))
        violated("'" + specs[0] + "' and its description '" + model->describe() + "' differ");
  }
  return 0;
}
