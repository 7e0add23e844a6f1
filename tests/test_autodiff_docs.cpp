// The code docs/autodiff.md shows, compiled and run here: each block between the lines that
// name it is what the page shows (`<!-- excerpt: tests/test_autodiff_docs.cpp -->`,
// checked by `ctest -L docs`), and the checks after it say that it does what the page says.
#include "autodiff_functors.hpp"
#include "tvsolve/autodiff.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/run_spec.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

using tvsolve_test::PaperLinear;

// examples/autodiff.cpp's functor.
struct CircleMeetsLine {
  template <class T>
  bool operator()(const T* x, const T& t, T* f) const {
    using std::cos;
    using std::sin;
    const T r = 1.0 + 0.3 * sin(t);
    f[0] = x[0] * x[0] + x[1] * x[1] - r * r;
    f[1] = x[1] - 0.5 * cos(t);
    return true;
  }
};

}  // namespace

TEST_CASE("docs/autodiff.md: fixed sizes, run-time sizes, one pass", "[autodiff][docs]") {
  const int m = 3, n = 5;
  // docs/autodiff.md, "Fixed sizes, run-time sizes":
  auto a = tvsolve::autodiff_problem<10, 11>("paper", PaperLinear{10, 11});      // M, N fixed
  auto b = tvsolve::autodiff_problem("paper", m, n, PaperLinear{m, n});          // m, n at run time
  tvsolve::AutoDiffProblem<PaperLinear, 10, 11, 12> c("paper", 10, 11, PaperLinear{10, 11});  // one pass
  // (end of the excerpt)
  CHECK(a->rows() == 10);
  CHECK(a->cols() == 11);
  CHECK(b->rows() == m);
  CHECK(b->cols() == n);
  CHECK(c.rows() == 10);
  CHECK(c.cols() == 11);
}

TEST_CASE("docs/autodiff.md: registered by name, the run completes", "[autodiff][docs]") {
  // docs/autodiff.md, "To reach `tvsolve run`":
  tvsolve::Plugins plugins = tvsolve::builtin_plugins();
  plugins.problems.add("circle-meets-line", "a breathing circle and a moving line", tvsolve::Schema(),
                       [](const tvsolve::Settings&, const tvsolve::BackendMaker&) {
                         return tvsolve::autodiff_problem<2, 2>("circle-meets-line", CircleMeetsLine{},
                                                                Eigen::Vector2d(0.8, 0.4));
                       });
  tvsolve::RunSpec spec;
  spec.problem = "circle-meets-line";
  spec.stepper = "mni";
  const tvsolve::Result result = tvsolve::run(plugins, spec);
  // (end of the excerpt)
  CHECK(result.summary.status == tvsolve::RunStatus::Completed);
  // The start matters: from the default zero start J is singular and the run diverges.
  CHECK(result.summary.mssre < 1e-3);
}
