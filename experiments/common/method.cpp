#include "tvsolve/experiments/method.hpp"

#include <stdexcept>

namespace tvsolve::experiments {

std::size_t method_index(const std::vector<Method>& methods, const std::string& label,
                         const std::string& experiment) {
  std::string known;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    if (methods[i].label == label) return i;
    known += (known.empty() ? "" : ", ") + methods[i].label;
  }
  throw std::invalid_argument(experiment + ": no method labelled '" + label +
                              "', which its assessment needs (methods: " + known + ")");
}

std::unique_ptr<Stepper> make_stepper(const Plugins& plugins, const Method& method,
                                      const Config& gains, const ReproductionOptions& options) {
  const Schema& schema = plugins.steppers.schema(method.stepper);
  Config settings;
  for (const auto& [key, value] : gains.entries())
    if (schema.find(key)) settings.set(key, value);
  for (const auto& [key, value] : method.settings.entries()) settings.set(key, value);
  const bool own_backend = !method.backend.empty();
  return plugins.stepper(method.stepper, settings, own_backend ? method.backend : options.backend,
                         own_backend ? Config{} : options.backend_settings);
}

}  // namespace tvsolve::experiments
