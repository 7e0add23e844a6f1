#include "tvsolve/c_locale.hpp"

#include <clocale>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <locale.h>

namespace tvsolve {
namespace {

// The "C" locale as a value, made once; uselocale() switches only the calling thread to it,
// so other threads (and the host's own formatting) keep theirs.
locale_t c_locale() {
  static const locale_t c = newlocale(LC_ALL_MASK, "C", nullptr);
  return c;
}

// The calling thread in the "C" locale while it lives.
class InCLocale {
 public:
  InCLocale() : before_(uselocale(c_locale())) {}
  ~InCLocale() { uselocale(before_); }
  InCLocale(const InCLocale&) = delete;
  InCLocale& operator=(const InCLocale&) = delete;

 private:
  locale_t before_;
};

}  // namespace

double c_strtod(const char* text, char** end) { return strtod_l(text, end, c_locale()); }

int c_snprintf(char* out, std::size_t size, const char* format, ...) {
  const InCLocale c;
  std::va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(out, size, format, args);
  va_end(args);
  return n;
}

}  // namespace tvsolve
