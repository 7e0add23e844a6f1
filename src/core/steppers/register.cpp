// The five rules by name, with their gains as declared settings.
#include "tvsolve/plugins.hpp"
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {
namespace {

using S = const Settings&;
using M = const BackendMaker&;

// The factory of a rule whose one gain is eta (ZNN, ZDT).
template <class Rule, class Options>
StepperRegistry::Factory eta_rule() {
  return [](S s, M backend) {
    Options o;
    o.eta = s.real("eta");
    return std::make_unique<Rule>(backend(), o);
  };
}

}  // namespace

void register_core_steppers(StepperRegistry& registry) {
  const ZnnOptions znn;
  const ZdtOptions zdt;
  const MniOptions mni;
  const NsnOptions nsn;
  // Shared by the two integral rules (docs/theory.md §9).
  const Schema anti_windup = Schema().real(
      "accumulator_limit", nsn.accumulator_limit,
      "anti-windup: clamp each component of the sum of e_j to [-L, L]; 0: unbounded (the papers')",
      Range::at_least(0.0));
  registry
      .add("nri", "Newton-Raphson iteration, seed 000 eq. (3)", Schema(),
           [](S, M backend) { return std::make_unique<Nri>(backend()); })
      .add("znn", "zeroing neural network, Euler (ZDE), seed 000 eq. (9)",
           Schema().real("eta", znn.eta, "gain; stable for 0 < eta < 2", Range::open(0.0, 2.0)),
           eta_rule<Znn, ZnnOptions>())
      .add("zdt", "zeroing dynamics, Taylor 3-step (ZDT), seed 001 Table I",
           Schema().real("eta", zdt.eta, "gain; stable for 0 < eta < 1", Range::open(0.0, 1.0)),
           eta_rule<Zdt, ZdtOptions>())
      .add("mni", "modified Newton integration, seed 000 eq. (8)",
           Schema()
               .real("theta", mni.theta, "integral gain theta = beta*Delta^2; seed 000: 0 < theta < 1",
                     Range::open(0.0, 1.0))
               .include(anti_windup),
           [](S s, M backend) {
             MniOptions o;
             o.theta = s.real("theta");
             o.accumulator_limit = s.real("accumulator_limit");
             return std::make_unique<Mni>(backend(), o);
           })
      .add("nsn", "noise-suppressing Newton (DTNSN), seed 001 eq. (8)",
           Schema()
               .real("a1", nsn.a1, "proportional gain; stable region 0 < a1 < 2, 2*a1 + a2 < 4",
                     Range::open(0.0, 2.0))
               .real("a2", nsn.a2, "integral gain; stable region a2 > 0, 2*a1 + a2 < 4",
                     Range::open(0.0, 4.0))
               .include(anti_windup),
           [](S s, M backend) {
             NsnOptions o;
             o.a1 = s.real("a1");
             o.a2 = s.real("a2");
             o.accumulator_limit = s.real("accumulator_limit");
             return std::make_unique<Nsn>(backend(), o);
           });
}

}  // namespace tvsolve
