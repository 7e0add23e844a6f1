// The tolerances Table I's verdicts and explanation are decided with, stated once.
#pragma once

namespace tvsolve::experiments::table1 {

inline constexpr double kOrder = 0.25;      // a measured order p is O(Δ^q) when |p − q| ≤ this
inline constexpr double kAgree = 0.1;       // a deterministic value "agrees" within 10 %
inline constexpr double kRandomSize = 0.25; // a random maximum "agrees" within 25 %
inline constexpr double kSame = 1e-3;       // "unchanged to rounding": within 0.1 %
inline constexpr double kOffset = 0.05;     // a measured offset "is" a closed form within 5 %
inline constexpr double kMuchSmaller = 10.0;      // "much smaller": by a decade at least
inline constexpr double kDistinctlyFaster = 1.5;  // "the fastest": the others take 1.5× its time
inline constexpr double kNearSingular = 0.05;     // σ_min(P) below this: P(t) "nears singularity"

}  // namespace tvsolve::experiments::table1
