// Numbers to and from text in the "C" locale, whatever locale the process has: a host that
// called setlocale(LC_ALL, "") (Python's locale.setlocale, under de_DE.UTF-8) makes strtod
// refuse "0.25" and printf write "0,25"; one that set std::locale::global makes a new
// ostringstream write "0,25" too. Every number the library reads or writes goes through these
// (tests/test_locale.cpp runs the formats under a comma locale).
#pragma once

#include <cstddef>
#include <locale>
#include <sstream>
#include <string>

namespace tvsolve {

// std::strtod as in the "C" locale.
double c_strtod(const char* text, char** end);

// std::snprintf as in the "C" locale.
int c_snprintf(char* out, std::size_t size, const char* format, ...)
    __attribute__((format(printf, 3, 4)));

// An std::ostringstream that writes numbers as the "C" locale does (a '.' for the point, no
// thousands separators), whatever std::locale::global holds.
class TextStream : public std::ostringstream {
 public:
  TextStream() { imbue(std::locale::classic()); }
};

}  // namespace tvsolve
