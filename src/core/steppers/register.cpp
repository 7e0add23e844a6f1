// The five rules by name, with their gains as declared settings.
#include "tvsolve/plugins.hpp"
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {
namespace {

using S = const Settings&;
using M = const BackendMaker&;

// A rule built from its options, read by the options' own declaration.
template <class Rule, class Options>
StepperRegistry::Factory rule_of() {
  return [](S s, M backend) {
    return std::make_unique<Rule>(backend(), Options::settings().read(s));
  };
}

}  // namespace

void register_core_steppers(StepperRegistry& registry) {
  registry
      .add("nri", "Newton-Raphson iteration, seed 000 eq. (3)", Schema(),
           [](S, M backend) { return std::make_unique<Nri>(backend()); })
      .add("znn", "zeroing neural network, Euler (ZDE), seed 000 eq. (9)",
           ZnnOptions::settings().schema(), rule_of<Znn, ZnnOptions>())
      .add("zdt", "zeroing dynamics, Taylor 3-step (ZDT), seed 001 Table I",
           ZdtOptions::settings().schema(), rule_of<Zdt, ZdtOptions>())
      .add("mni", "modified Newton integration, seed 000 eq. (8)",
           MniOptions::settings().schema(), rule_of<Mni, MniOptions>())
      .add("nsn", "noise-suppressing Newton (DTNSN), seed 001 eq. (8)",
           NsnOptions::settings().schema(), rule_of<Nsn, NsnOptions>());
}

}  // namespace tvsolve
