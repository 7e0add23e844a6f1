// What the fuzz targets share: reading structured values from the fuzzer's
// bytes, and the one way a target reports a broken property.
#pragma once

#include "tvsolve/builtin.hpp"
#include "tvsolve/config.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

// Before the first input, every backend is made once: what one starts for the process's life
// (the petsc backend starts PETSc, and MPI with it, which cannot be started again once ended)
// is then started outside every input, so libFuzzer's leak check of an input never sees it, and
// scripts/lsan-suppressions.txt names what PETSc and MPI still hold at exit.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const tvsolve::Plugins& plugins = tvsolve::builtin_plugins();
  for (const std::string& name : plugins.backends.names()) plugins.backends.create(name, {});
  return 0;
}

namespace tvsolve_fuzz {

// A broken property is a crash the fuzzer keeps: print why, then abort.
[[noreturn]] inline void violated(const std::string& why) {
  std::fprintf(stderr, "fuzz property violated: %s\n", why.c_str());
  std::abort();
}

// True when no integer setting of `config` exceeds `limit`: plugins are made only
// then (a 4000 x 4000 problem is a legal request that takes seconds to build).
inline bool small_sizes(const tvsolve::Config& config, long limit = 64) {
  for (const auto& [key, value] : config.entries()) {
    try {
      if (std::abs(tvsolve::parse_integer(value, key)) > limit) return false;
    } catch (const std::invalid_argument&) {
    }
  }
  return true;
}

inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

// Reads bytes front to back; past the end every read is zero.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  double raw_double() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = bits << 8 | byte();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // A number that makes numerical code suffer, or any bit pattern.
  double hard_double() {
    const std::uint8_t pick = byte();
    switch (pick % 20) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return 1.0;
      case 3: return -1.0;
      case 4: return std::numeric_limits<double>::quiet_NaN();
      case 5: return std::numeric_limits<double>::infinity();
      case 6: return -std::numeric_limits<double>::infinity();
      case 7: return std::numeric_limits<double>::denorm_min();
      case 8: return -std::numeric_limits<double>::min();
      case 9: return 1e-300;
      case 10: return 1e300;
      case 11: return std::numeric_limits<double>::max();
      case 12: return std::numeric_limits<double>::epsilon();
      case 13: return 0.5 + (pick >> 5);
      default: return raw_double();
    }
  }
  // A finite scale for a whole matrix: 1, tiny or huge.
  double scale() {
    static const double scales[] = {1.0, 1.0, 1e-8, 1e8, 1e-150, 1e150, 1e-300, 1e300};
    return scales[byte() % 8];
  }
  std::string rest() {
    const std::string out(reinterpret_cast<const char*>(data_ + at_), size_ - at_);
    at_ = size_;
    return out;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace tvsolve_fuzz
