// The one function every text of a figure reaches gnuplot through (report::gnuplot_string),
// and the escaping of every error line (printable, message_line). Properties, for any bytes:
// the gnuplot text is one single-quoted literal that ends only at its last byte (every
// quote inside comes doubled), holds no newline, NUL or other control byte that would end
// the command, and is valid UTF-8; text without special bytes is kept as it is; a message
// line holds no control byte, is valid UTF-8 and is bounded whatever the input's length.
#include "fuzz_support.hpp"

#include "tvsolve/printable.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include <string>

using tvsolve_fuzz::violated;

namespace {

bool control_free(const std::string& text) {
  for (unsigned char c : text)
    if (c < 0x20 || c == 0x7f) return false;
  return true;
}

void check_literal(const std::string& input) {
  const std::string literal = tvsolve::report::gnuplot_string(input);
  if (literal.size() < 2 || literal.front() != '\'' || literal.back() != '\'')
    violated("gnuplot_string is not in single quotes: " + literal);
  // gnuplot's scanner: a quote inside ends the string unless the next byte is a quote too.
  std::string inside;
  for (std::size_t i = 1; i + 1 < literal.size(); ++i) {
    if (literal[i] == '\'') {
      if (i + 2 >= literal.size() || literal[i + 1] != '\'')
        violated("gnuplot_string ends before its last byte: " + literal);
      ++i;
    }
    inside += literal[i];
  }
  if (!control_free(literal)) violated("gnuplot_string holds a control byte: " + literal);
  if (!tvsolve::valid_utf8(literal)) violated("gnuplot_string is not UTF-8: " + literal);
  if (inside != tvsolve::printable(input)) violated("gnuplot_string is not printable(text) quoted");
  bool plain = true;
  for (unsigned char c : input) plain = plain && c >= 0x20 && c < 0x7f && c != '\\';
  if (plain && inside != input) violated("gnuplot_string changed plain text: " + input);
}

void check_message(const std::string& input) {
  for (std::size_t most : {std::size_t{0}, std::size_t{7}, std::size_t{64}, tvsolve::kMessageBytes}) {
    const std::string line = tvsolve::message_line(input, most);
    if (!control_free(line)) violated("message_line holds a control byte");
    if (!tvsolve::valid_utf8(line)) violated("message_line is not UTF-8");
    // An escape is at most 8 bytes per input byte ("\u{0085}" for 2 bytes, "\x00" for 1).
    if (input.size() > most && line.size() > 4 * (most + 8) + 64)
      violated("message_line is not bounded: " + std::to_string(line.size()) + " bytes");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  check_literal(input);
  check_message(input);
  return 0;
}
