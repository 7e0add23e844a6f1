// The butterfly's claims (seed 001, Figs. 1–2), decided on the steady-state
// error (t ∈ [settled, T)) with the thresholds below.
#include "tvsolve/experiments/serial_butterfly.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/report/files.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tvsolve::experiments {
namespace {

using report::sci;

constexpr double kAsLowAs = 1e-6;    // the seed's "as low as 10⁻⁶"
constexpr double kCoincides = 1e-3;  // m: a path "coincides" within a millimetre
constexpr double kDiverged = 1.0;    // m: an error "almost 10 m" is at least a metre
constexpr double kRejected = 1.1;    // the bias is rejected: within 10 % of the noise-free error

}  // namespace

std::vector<Claim> assess_serial_butterfly(const SerialButterflyResults& r) {
  const SerialButterflyOptions& o = r.options;
  const double T = o.duration;
  auto settled = [&](const TrackingRun& run) { return max_error(run, o.settled, T); };
  auto settled_text = [&](const TrackingRun& run) { return error_text(run, o.settled, T); };
  TextStream window;
  window << "t ∈ [" << o.settled << ", " << T << ")";
  const TrackingRun& dtnsn = r.run(1, "DTNSNS");
  std::vector<Claim> out;

  Claim low;
  low.key = "dtnsns-as-low-as";
  low.paper = "Under Ξ = " + number_text(o.bias, 3) +
              ", DTNSNS's steady-state residual error is as low as " + power_text(kAsLowAs) +
              " (Fig. 1d)";
  low.ours = "max over " + window.str() + ": " + settled_text(dtnsn) + " (raw injection " +
             settled_text(r.run(2, "DTNSNS")) + "; zero noise " + settled_text(r.run(0, "DTNSNS")) +
             ")";
  low.numbers = {{"steady", settled(dtnsn)}, {"noise_free", settled(r.run(0, "DTNSNS"))}};
  low.verdict = settled(dtnsn) <= 10 * kAsLowAs                             ? Verdict::Confirmed
                : settled(dtnsn) <= kRejected * settled(r.run(0, "DTNSNS")) ? Verdict::Partly
                                                                            : Verdict::NotConfirmed;
  low.why =
      "the bias is rejected (the steady state is the noise-free error), but that error is "
      "l²·|r̈_d|/a2 — " +
      sci(o.dt * o.dt * r.path.peak_acceleration / o.a2) +
      " m at this path's peak acceleration of " + sci(r.path.peak_acceleration, 2) +
      " m/s²; seed 001 gives neither its path's size nor its gains";
  out.push_back(low);

  Claim coincides;
  coincides.key = "dtnsns-coincides";
  coincides.paper = "…so the end effector's path coincides with the butterfly (Fig. 1b)";
  coincides.ours = "max error over " + window.str() + ": " + settled_text(dtnsn) + " on a " +
                   number_text(r.path.extent.x(), 2) + " m figure, after a start-up transient of " +
                   error_text(dtnsn, 0, o.settled);
  coincides.numbers = {{"steady", settled(dtnsn)}};
  coincides.verdict = settled(dtnsn) < kCoincides ? Verdict::Confirmed : Verdict::NotConfirmed;
  out.push_back(coincides);

  Claim range;
  range.key = "joints-in-range";
  range.paper = "The joints rotate within the normal working range (Fig. 1c)";
  const bool symmetric = r.upper.size() > 0 && (r.upper + r.lower).cwiseAbs().maxCoeff() < 1e-12 &&
                         (r.upper.array() == r.upper[0]).all();
  const std::string limits =
      symmetric ? "±" + number_text(r.upper[0] * 180.0 / kPi, 3) + "°" : "the limits";
  range.ours =
      dtnsn.limit_margin >= 0
          ? "inside " + limits + " all along, at least " + sci(dtnsn.limit_margin, 2) + " rad away"
          : "leaves a limit by " + sci(-dtnsn.limit_margin, 2) + " rad";
  range.numbers = {{"margin", dtnsn.limit_margin}};
  range.verdict = dtnsn.limit_margin >= 0 ? Verdict::Confirmed : Verdict::NotConfirmed;
  out.push_back(range);

  Claim diverge;
  diverge.key = "others-diverge";
  diverge.paper =
      "NRIS's path completely diverges from the butterfly, its steady-state error "
      "almost 10 m, and so do ZDES's and ZDTS's (Fig. 2)";
  TextStream ours;
  ours << "steady state, injected l·Ξ: NRIS " << settled_text(r.run(1, "NRIS")) << ", ZDES "
       << settled_text(r.run(1, "ZDES")) << ", ZDTS " << settled_text(r.run(1, "ZDTS"))
       << "; injected raw: " << settled_text(r.run(2, "NRIS")) << ", "
       << settled_text(r.run(2, "ZDES")) << ", " << settled_text(r.run(2, "ZDTS"));
  diverge.ours = ours.str();
  double smallest = 1e300;
  for (const char* m : {"NRIS", "ZDES", "ZDTS"})
    smallest = std::min(smallest, std::isnan(settled(r.run(1, m))) ? 1e300 : settled(r.run(1, m)));
  diverge.numbers = {{"smallest", smallest}};
  diverge.verdict = smallest > kDiverged ? Verdict::Confirmed : Verdict::NotConfirmed;
  diverge.why = "with l·Ξ injected the bias is " + number_text(1e3 * o.dt * o.bias, 3) +
                " mm per step, and their offsets are l·Ξ·√" + std::to_string(r.rows) +
                " (NRIS) and l·Ξ·√" + std::to_string(r.rows) +
                "/a2 (ZDES, ZDTS): millimetres. Raw, they are metres, the seed's size, but an arm "
                "whose links add up to " +
                number_text(r.reach, 3) + " m cannot be 10 m off a path inside its workspace";
  out.push_back(diverge);
  return out;
}

}  // namespace tvsolve::experiments
