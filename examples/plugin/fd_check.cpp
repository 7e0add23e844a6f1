// The problem's derivatives against central differences, with the installed test helper
// (no test framework): J_f_x and f_t at 50 points (x, t), for the default settings and others.
#include "breathing_sphere.hpp"

#include <tvsolve/testing/fd_check.hpp>

#include <cstdio>

int main() {
  int failures = 0;
  for (const breathing::Options& options :
       {breathing::Options{}, breathing::Options{2.5, 3.0}, breathing::Options{0.3, -7.0}}) {
    const breathing::BreathingSphere problem(options);
    const tvsolve::testing::FdReport report = tvsolve::testing::fd_check(problem);
    std::printf("radius %g, omega %g: J_f_x error %.1e, f_t error %.1e: %s\n", options.radius,
                options.omega, report.worst.jacobian, report.worst.time_derivative,
                report.passed ? "passed" : report.message.c_str());
    failures += !report.passed;
  }
  return failures == 0 ? 0 : 1;
}
