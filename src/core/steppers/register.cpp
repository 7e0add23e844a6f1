#include "tvsolve/builtin.hpp"

namespace tvsolve {
namespace {

std::unique_ptr<PseudoInverse> backend_from(const Config& config) {
  return builtin_backends().create(config.get_string("backend", "cod"), config);
}

}  // namespace

void register_builtin_steppers(Registry<Stepper>& registry) {
  registry.add("nri", "Newton-Raphson iteration, seed 000 eq. (3)", [](const Config& c) {
    return make_nri(backend_from(c));
  });
  registry.add("znn", "zeroing neural network, Euler (ZDE), seed 000 eq. (9); gain eta",
               [](const Config& c) {
                 ZnnOptions o;
                 o.eta = c.get_double("eta", o.eta);
                 return make_znn(backend_from(c), o);
               });
  registry.add("zdt", "zeroing dynamics, Taylor 3-step (ZDT), seed 001 Table I; gain eta",
               [](const Config& c) {
                 ZdtOptions o;
                 o.eta = c.get_double("eta", o.eta);
                 return make_zdt(backend_from(c), o);
               });
  registry.add("mni", "modified Newton integration, seed 000 eq. (8); gain theta",
               [](const Config& c) {
                 MniOptions o;
                 o.theta = c.get_double("theta", o.theta);
                 return make_mni(backend_from(c), o);
               });
  registry.add("nsn", "noise-suppressing Newton (DTNSN), seed 001 eq. (8); gains a1, a2",
               [](const Config& c) {
                 NsnOptions o;
                 o.a1 = c.get_double("a1", o.a1);
                 o.a2 = c.get_double("a2", o.a2);
                 return make_nsn(backend_from(c), o);
               });
}

}  // namespace tvsolve
