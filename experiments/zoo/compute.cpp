// The zoo's runs: every (problem, Δ, method, noise) cell from the problem's own initial state,
// and the zero-noise Δ ladder the orders are fitted over.
#include "tvsolve/experiments/zoo.hpp"

#include "tvsolve/problems/bratu_classic.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tvsolve::experiments {
namespace {

const char* const kZooLabels[] = {"NRI", "ZNN", "ZDT", "MNI", "NSN"};
const char* const kZooNoises[] = {"zero", "constant", "linear", "random"};

void check(const ZooOptions& o) {
  if (o.dts.size() != 2)
    throw std::invalid_argument("zoo: two sampling periods are needed, the coarse and the fine");
  if (o.problems.empty()) throw std::invalid_argument("zoo: no problem to run");
  if (!(o.tf > 0.0)) throw std::invalid_argument("zoo: tf must be positive");
  for (const char* label : kZooLabels) method_index(o.methods, label, "zoo");
  for (const char* key : kZooNoises) {
    bool found = false;
    for (const ZooNoise& n : o.noises) found = found || n.key == key;
    if (!found)
      throw std::invalid_argument(std::string("zoo: no noise with key '") + key +
                                  "', which its assessment needs (zero, constant, linear, random)");
  }
}

// The problem's settings for this run: bratu-classic's ramp is the run's span (a problem does
// not see it), and a stepper that cannot watch the fold (ceres) runs it without the watch.
Config settings_for(const ZooProblem& p, const ZooOptions& o, bool watches) {
  Config c = p.settings;
  if (p.problem == kZooFoldProblem) {
    c.set("ramp", o.tf);
    if (!watches) c.set("fold_tol", 0.0);
  }
  return c;
}

ZooCell run_cell(const Plugins& plugins, const ZooProblem& zp, const ZooOptions& o,
                 const Method& method, double dt, const ZooNoise& noise) {
  const auto stepper = make_stepper(
      plugins, method,
      Config().set("theta", o.gain).set("eta", o.gain).set("a1", o.a1).set("a2", o.a2), o);
  const auto problem =
      plugins.problem(zp.problem, settings_for(zp, o, stepper->estimates_smallest_singular_value()));
  const auto disturbance = plugins.disturbance(noise.spec, o.seed);
  SimulateOptions so;
  so.t0 = 0.0;
  so.tf = o.tf;
  so.dt = dt;
  so.injection = o.injection;
  so.window_set = true;
  so.window = o.window();
  Result result = simulate(*problem, *stepper, *disturbance, problem->default_initial_state(), so);
  ZooCell c;
  c.summary = result.summary;
  c.end_t = result.trace.empty() ? std::numeric_limits<double>::quiet_NaN() : result.trace.back().t;
  const auto* bratu = dynamic_cast<const BratuClassicProblem*>(problem.get());
  c.end_lambda = bratu ? bratu->lambda(c.end_t) : std::numeric_limits<double>::quiet_NaN();
  c.trace = std::move(result.trace);
  return c;
}

}  // namespace

std::vector<ZooProblem> zoo_problems() {
  return {
      {"matrix-inverse-zhang", "matrix-inverse", Config().set("family", "zhang"),
       "2×2 rotation, X* = Aᵀ", true},
      {"matrix-inverse-random", "matrix-inverse",
       Config().set("family", "random").set("n", 4).set("cond", 10.0), "4×4, cond 10", true},
      {"pseudo-inverse", "pseudo-inverse", Config().set("m", 2).set("n", 4), "A 2×4", true},
      {"sylvester", "sylvester", Config().set("m", 3).set("n", 2), "X 3×2", true},
      {"lyapunov", "lyapunov", Config().set("n", 3), "X 3×3 symmetric", true},
      {"qp", "qp", Config().set("n", 6).set("m", 3), "6 variables, 3 constraints", true},
      {"matrix-sqrt", "matrix-sqrt", Config().set("n", 3), "X 3×3", false},
      {kZooFoldProblem, "bratu-classic",
       Config().set("n", 49).set("lambda0", 1.0).set("lambda1", 8.0), "7×7 grid, λ from 1 to 8",
       false},
  };
}

std::vector<Method> zoo_methods() {
  std::vector<Method> m = {{"NRI", "nri"}, {"ZNN", "znn"}, {"ZDT", "zdt"}, {"MNI", "mni"},
                           {"NSN", "nsn"}};
#ifdef TVSOLVE_HAVE_CERES
  m.push_back({kBaselineLabel, "ceres"});
#endif
  return m;
}

std::vector<ZooProblem> select_zoo_problems(const std::string& keys) {
  const std::vector<ZooProblem> all = zoo_problems();
  std::vector<std::string> wanted;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = keys.find(',', start);
    wanted.push_back(keys.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::string known;
  for (const ZooProblem& p : all) known += (known.empty() ? "" : ", ") + p.key;
  for (const std::string& w : wanted) {
    bool found = false;
    for (const ZooProblem& p : all) found = found || p.key == w;
    if (!found)
      throw std::invalid_argument("problems: no zoo problem '" + w + "' (known: " + known + ")");
  }
  std::vector<ZooProblem> out;
  for (const ZooProblem& p : all)
    for (const std::string& w : wanted)
      if (p.key == w) {
        out.push_back(p);
        break;
      }
  return out;
}

std::size_t ZooResults::problem_index(const std::string& key) const {
  for (std::size_t i = 0; i < options.problems.size(); ++i)
    if (options.problems[i].key == key) return i;
  throw std::invalid_argument("zoo: no problem '" + key + "' in this run");
}

const ZooCell& ZooResults::cell(const std::string& problem, std::size_t dt,
                                const std::string& label, const std::string& noise) const {
  std::size_t w = 0;
  while (w < options.noises.size() && options.noises[w].key != noise) ++w;
  return cells.at(problem_index(problem))
      .at(dt)
      .at(method_index(options.methods, label, "zoo"))
      .at(w);
}

ZooResults compute_zoo(const Plugins& plugins, const ZooOptions& options,
                       const Progress& progress) {
  check(options);
  const ZooOptions& o = options;
  ZooResults r;
  r.options = o;
  const std::size_t P = o.problems.size(), D = o.dts.size(), S = o.methods.size(),
                    W = o.noises.size(), L = o.ladder.size();
  std::size_t zero = 0;
  while (o.noises[zero].key != "zero") ++zero;
  r.cells.assign(P, std::vector<std::vector<std::vector<ZooCell>>>(
                        D, std::vector<std::vector<ZooCell>>(S, std::vector<ZooCell>(W))));
  r.ladder.assign(P, std::vector<std::vector<ZooCell>>(S, std::vector<ZooCell>(L)));
  RunCounter ran(progress, static_cast<long>(P * S * (D * W + L)));
  for (std::size_t p = 0; p < P; ++p) {
    r.unknowns.push_back(plugins.problem(o.problems[p].problem, o.problems[p].settings)->cols());
    for (std::size_t s = 0; s < S; ++s) {
      for (std::size_t d = 0; d < D; ++d)
        for (std::size_t w = 0; w < W; ++w) {
          r.cells[p][d][s][w] =
              run_cell(plugins, o.problems[p], o, o.methods[s], o.dts[d], o.noises[w]);
          ran();
        }
      for (std::size_t l = 0; l < L; ++l) {
        r.ladder[p][s][l] =
            run_cell(plugins, o.problems[p], o, o.methods[s], o.ladder[l], o.noises[zero]);
        ran();
      }
    }
  }
  return r;
}

}  // namespace tvsolve::experiments
