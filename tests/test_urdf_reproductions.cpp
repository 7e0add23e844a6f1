// The arms' reproductions through the shipped URDF files (the `urdf` setting of
// puma560 and panda-clover, docs/robots.md "Reproductions through URDF") give
// the DH plugins' numbers: for every run that tracks, every reported measure and
// every sample of its trace, to 1e-10; the sweep and ω* likewise. A run that does
// not track — the seed's ω = 200 throws the PUMA's position-level rules off the
// path, its joints spinning at 10⁶–10⁹ rad/s — is chaotic: a rounding difference
// grows to everything, so there the two must agree only that it does not track.
#ifdef TVSOLVE_HAVE_URDF

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/reproductions.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using tvsolve::Config;
using tvsolve::builtin_plugins;
using tvsolve::experiments::ReproductionData;
using tvsolve::experiments::ReproductionOutcome;
using tvsolve::experiments::reproduce;

namespace {

const std::string kModels = std::string(TVSOLVE_SOURCE_DIR) + "/models/";

// |a − b| ≤ 1e-10 · max(1, |a|); NaN matches NaN and an infinity itself.
bool close(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= 1e-10 * std::max(1.0, std::abs(a));
}

// The largest difference found, and where, for the failure message.
struct Worst {
  double difference = 0.0;
  std::string where;
  long compared = 0;
  void see(double a, double b, const std::string& at) {
    ++compared;
    if (close(a, b)) return;
    const double d = std::isfinite(a - b) ? std::abs(a - b) : INFINITY;
    if (where.empty() || d > difference) difference = d, where = at;
  }
};

// A run tracks when it completed and no joint ever moved faster than 100 rad/s (a real
// arm's joints stay below about 10); the sweep's runs, whose rates are not kept, when their
// error stays below 10 cm (more than the paths' size: an arm past that is lost).
constexpr double kTrackingRate = 100.0;
constexpr double kLost = 0.1;

bool tracks(const tvsolve::experiments::RunRecord& r) {
  return r.summary.status == tvsolve::RunStatus::Completed &&
         r.number("peak_rate") <= kTrackingRate;
}

Worst compare(const ReproductionData& dh, const ReproductionData& urdf, long* chaotic = nullptr) {
  Worst w;
  REQUIRE(dh.runs.size() == urdf.runs.size());
  for (std::size_t i = 0; i < dh.runs.size(); ++i) {
    const auto& a = dh.runs[i];
    const auto& b = urdf.runs[i];
    REQUIRE(a.texts == b.texts);
    std::string name;
    for (const auto& [k, v] : a.texts) name += k + "=" + v + " ";
    if (!tracks(a)) {
      w.see(0.0, tracks(b) ? 1.0 : 0.0, name + "tracks (the DH run does not)");
      if (chaotic) ++*chaotic;
      continue;
    }
    REQUIRE(a.numbers.size() == b.numbers.size());
    for (std::size_t j = 0; j < a.numbers.size(); ++j)
      w.see(a.numbers[j].second, b.numbers[j].second, name + a.numbers[j].first);
    w.see(static_cast<double>(a.summary.status), static_cast<double>(b.summary.status),
          name + "status");
    w.see(static_cast<double>(a.summary.steps), static_cast<double>(b.summary.steps),
          name + "steps");
    w.see(static_cast<double>(a.trace.size()), static_cast<double>(b.trace.size()),
          name + "trace length");
    for (std::size_t k = 0; k < std::min(a.trace.size(), b.trace.size()); ++k) {
      w.see(a.trace[k].t, b.trace[k].t, name + "trace t " + std::to_string(k));
      w.see(a.trace[k].residual, b.trace[k].residual, name + "trace " + std::to_string(k));
    }
  }
  REQUIRE(dh.numbers.size() == urdf.numbers.size());
  for (std::size_t j = 0; j < dh.numbers.size(); ++j)
    w.see(dh.numbers[j].second, urdf.numbers[j].second, dh.numbers[j].first);
  REQUIRE(dh.series.size() == urdf.series.size());
  for (std::size_t j = 0; j < dh.series.size(); ++j) {
    REQUIRE(dh.series[j].second.size() == urdf.series[j].second.size());
    for (std::size_t k = 0; k < dh.series[j].second.size(); ++k) {
      const double a = dh.series[j].second[k], b = urdf.series[j].second[k];
      if (dh.series[j].first != "sweep.scales" && !(a < kLost))
        w.see(0.0, b < kLost ? 1.0 : 0.0, dh.series[j].first + " is lost (the DH run is)");
      else
        w.see(a, b, dh.series[j].first);
    }
  }
  return w;
}

// The paper's rows only: the Ceres baseline iterates to a tolerance, which a
// difference of one rounding may cross at another iteration.
Config settings(const std::string& urdf) {
  Config c;
  c.set("conventions", "false").set("methods", "MNI=mni,ZNN=znn,NRI=nri");
  if (!urdf.empty()) c.set("urdf", urdf);
  return c;
}

void check_same(const std::string& name, const std::string& file, long expect_chaotic) {
  const ReproductionOutcome dh = reproduce(builtin_plugins(), name, settings(""));
  const ReproductionOutcome urdf = reproduce(builtin_plugins(), name, settings(kModels + file));
  long chaotic = 0;
  const Worst w = compare(dh.data, urdf.data, &chaotic);
  INFO(name << " through " << file << ": " << w.compared << " values compared; worst "
            << w.difference << " at " << w.where << "; " << chaotic << " runs do not track");
  CHECK(w.compared > 1000);
  CHECK(w.where.empty());
  CHECK(chaotic == expect_chaotic);
  // The same claims (their verdicts may rest on timings, which no two runs share), and the
  // report says which model ran.
  CHECK(dh.claims.size() == urdf.claims.size());
  CHECK_THAT(urdf.report.markdown, Catch::Contains("The arm is read from `" + kModels + file));
  CHECK_THAT(dh.report.markdown, !Catch::Contains("The arm is read from"));
}

}  // namespace

TEST_CASE("reproduce puma560 through models/puma560.urdf gives the DH plugin's numbers",
          "[reproductions][urdf]") {
  // The position level's 9 noisy runs, the velocity level's NRI (3) and ZNN (3, diverged).
  check_same("puma560", "puma560.urdf", 15);
}

TEST_CASE("reproduce panda-clover through models/panda.urdf gives the DH plugin's numbers",
          "[reproductions][urdf]") {
  check_same("panda-clover", "panda.urdf", 0);  // every run tracks
}

TEST_CASE("the urdf setting of a reproduction: another arm's file, a missing file",
          "[reproductions][urdf]") {
  // The UR5's file runs, but it is another arm: the numbers differ (the comparison can fail).
  const ReproductionOutcome dh = reproduce(builtin_plugins(), "panda-clover", settings(""));
  const ReproductionOutcome other =
      reproduce(builtin_plugins(), "panda-clover", settings(kModels + "iiwa7.urdf"));
  CHECK_FALSE(compare(dh.data, other.data).where.empty());
  CHECK_THROWS_WITH(reproduce(builtin_plugins(), "puma560", settings(kModels + "nonesuch.urdf")),
                    Catch::Contains("nonesuch.urdf"));
}

#endif  // TVSOLVE_HAVE_URDF
