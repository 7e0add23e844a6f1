// A 1 kHz control loop (docs/robots.md, "Real-time loop"): ticks released by
// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) at absolute times, each one
// MNI update of the UR5 (models/ur5.urdf through urdf-tracking, task = pose)
// tracking a circle under measurement noise (realtime_tick.hpp). It reports
// the compute time per tick (p50 / p99 / max), the wake-up latency and the
// deadlines missed (a tick that ends after the next release).
//
//   example_realtime_loop [--urdf FILE] [--rate HZ] [--seconds S] [--noise SPEC]
//                         [--home Q1,...] [--lock-memory] [--cpu N]
//
// --lock-memory calls mlockall(MCL_CURRENT | MCL_FUTURE); --cpu N pins the
// thread with sched_setaffinity. Either may be refused (no CAP_IPC_LOCK or
// RLIMIT_MEMLOCK, a CPU outside the container's set): the loop says so and runs.
// Exit 2 on a bad flag, one line.
#include "realtime_tick.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

struct Flags {
  realtime::TrackerSetup setup;
  bool lock_memory = false;
  int cpu = -1;
};

double number(const char* flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument(std::string(flag) + ": not a number: '" + text + "'");
  return v;
}

Flags parse(int argc, char** argv) {
  Flags f;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--urdf") f.setup.urdf = value();
    else if (a == "--rate") f.setup.rate_hz = number("--rate", value());
    else if (a == "--seconds") f.setup.seconds = number("--seconds", value());
    else if (a == "--noise") f.setup.noise = value();
    else if (a == "--home") f.setup.home = value();
    else if (a == "--lock-memory") f.lock_memory = true;
    else if (a == "--cpu") f.cpu = static_cast<int>(number("--cpu", value()));
    else throw std::invalid_argument("unknown flag '" + a + "'");
  }
  if (!(f.setup.rate_hz > 0.0 && f.setup.rate_hz <= 1e6))
    throw std::invalid_argument("--rate must be in (0, 1e6] Hz");
  if (!(f.setup.seconds > 0.0 && f.setup.seconds * f.setup.rate_hz <= 1e8))
    throw std::invalid_argument("--seconds must be > 0 (and at most 1e8 ticks)");
  return f;
}

long long nanoseconds(const timespec& t) {
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

timespec at(long long ns) {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / 1000000000LL);
  t.tv_nsec = static_cast<long>(ns % 1000000000LL);
  return t;
}

long long now() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);  // the vDSO: no kernel entry on Linux x86-64 and arm64
  return nanoseconds(t);
}

// The q-th quantile of the sorted `v`, nearest rank.
double quantile(const std::vector<long long>& v, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return static_cast<double>(v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)]);
}

void report(const char* what, std::vector<long long>& ns) {
  std::sort(ns.begin(), ns.end());
  std::printf("%-22s p50 %8.1f us   p99 %8.1f us   max %8.1f us\n", what,
              quantile(ns, 0.50) / 1e3, quantile(ns, 0.99) / 1e3,
              static_cast<double>(ns.back()) / 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  try {
    flags = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_realtime_loop: %s\n", e.what());
    return 2;
  }
  try {
    realtime::Tracker tracker(tvsolve::builtin_plugins(), flags.setup);
    const long ticks = std::lround(flags.setup.seconds * flags.setup.rate_hz);
    const long long period = std::llround(1e9 / flags.setup.rate_hz);
    std::vector<long long> compute(static_cast<std::size_t>(ticks));  // before the loop: no
    std::vector<long long> latency(static_cast<std::size_t>(ticks));  // allocation inside it

    std::string memory = "not locked (--lock-memory locks it)";
    if (flags.lock_memory)
      memory = mlockall(MCL_CURRENT | MCL_FUTURE) == 0
                   ? "locked (mlockall)"
                   : std::string("not locked: mlockall refused: ") + std::strerror(errno);
    std::string cpu = "not pinned (--cpu N pins it)";
    if (flags.cpu >= 0) {
      cpu_set_t set;
      CPU_ZERO(&set);
      if (flags.cpu < CPU_SETSIZE) CPU_SET(flags.cpu, &set);
      cpu = flags.cpu < CPU_SETSIZE && sched_setaffinity(0, sizeof set, &set) == 0
                ? "pinned to CPU " + std::to_string(flags.cpu)
                : "not pinned: sched_setaffinity refused CPU " + std::to_string(flags.cpu) +
                      ": " + std::strerror(errno == 0 ? EINVAL : errno);
    }

    long missed = 0;
    double last_error = 0.0;
    long long release = now() + period;
    for (long k = 0; k < ticks; ++k, release += period) {
      const timespec wake = at(release);
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
      }
      const long long start = now();
      last_error = tracker.tick(k);
      const long long end = now();
      compute[static_cast<std::size_t>(k)] = end - start;
      latency[static_cast<std::size_t>(k)] = start - release;
      if (end > release + period) ++missed;
    }

    std::printf("realtime_loop: %s, pose task, circle of %.3g m in %.3g s, MNI, noise %s\n",
                flags.setup.urdf.c_str(), flags.setup.radius, flags.setup.seconds,
                flags.setup.noise.c_str());
    std::printf("%.6g Hz, %ld ticks; memory %s; thread %s\n", flags.setup.rate_hz, ticks,
                memory.c_str(), cpu.c_str());
    report("compute per tick", compute);
    report("wake-up latency", latency);
    std::printf("deadlines missed       %ld of %ld\n", missed, ticks);
    std::printf("error at the last tick %.3e (position and orientation, before its update)\n",
                last_error);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_realtime_loop: %s\n", e.what());
    return 2;
  }
  return 0;
}
