#include "tvsolve/printable.hpp"

#include <cstdint>
#include <cstdio>

namespace tvsolve {
namespace {

// The length of the valid UTF-8 sequence at text[i] and its code point; 0 where the
// bytes there are not one (a stray continuation byte, an overlong form, a surrogate, a
// code point past U+10FFFF, a sequence cut off).
std::size_t utf8_at(std::string_view text, std::size_t i, std::uint32_t& code) {
  const auto byte = [&](std::size_t j) { return static_cast<unsigned char>(text[j]); };
  const unsigned char lead = byte(i);
  std::size_t size = 0;
  std::uint32_t least = 0;
  if (lead < 0x80) return code = lead, 1;
  if (lead >= 0xc2 && lead <= 0xdf) size = 2, code = lead & 0x1f, least = 0x80;
  else if (lead >= 0xe0 && lead <= 0xef) size = 3, code = lead & 0x0f, least = 0x800;
  else if (lead >= 0xf0 && lead <= 0xf4) size = 4, code = lead & 0x07, least = 0x10000;
  else return 0;
  if (i + size > text.size()) return 0;
  for (std::size_t j = 1; j < size; ++j) {
    if ((byte(i + j) & 0xc0) != 0x80) return 0;
    code = (code << 6) | (byte(i + j) & 0x3f);
  }
  if (code < least || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return size;
}

// Code points that move or hide the text around them without being seen.
bool invisible_control(std::uint32_t c) {
  return (c >= 0x80 && c <= 0x9f) || (c >= 0x200b && c <= 0x200f) || c == 0x2028 ||
         c == 0x2029 || (c >= 0x202a && c <= 0x202e) || (c >= 0x2066 && c <= 0x2069) ||
         c == 0xfeff;
}

void append_escape(std::string& out, const char* format, unsigned value) {
  char code[16];
  std::snprintf(code, sizeof code, format, value);
  out += code;
}

// The start of the character that holds byte i of valid-or-not UTF-8: i itself unless
// it is a continuation byte of a sequence that began at most 3 bytes before.
std::size_t character_start(std::string_view text, std::size_t i) {
  if (i >= text.size()) return text.size();
  for (std::size_t back = 0; back < 4 && i >= back; ++back) {
    std::uint32_t code = 0;
    const std::size_t start = i - back;
    const std::size_t size = utf8_at(text, start, code);
    if (size > back) return start;
    if ((static_cast<unsigned char>(text[start]) & 0xc0) != 0x80) break;
  }
  return i;
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t code = 0;
    const std::size_t size = utf8_at(text, i, code);
    if (size == 0) {  // not UTF-8: the byte itself, escaped
      append_escape(out, "\\x%02x", static_cast<unsigned char>(text[i]));
      ++i;
      continue;
    }
    if (code == '\n') out += "\\n";
    else if (code == '\r') out += "\\r";
    else if (code == '\t') out += "\\t";
    else if (code < 0x20 || code == 0x7f) append_escape(out, "\\x%02x", code);
    else if (invisible_control(code)) append_escape(out, "\\u{%04x}", code);
    else out.append(text.substr(i, size));
    i += size;
  }
  return out;
}

bool valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t code = 0;
    const std::size_t size = utf8_at(text, i, code);
    if (size == 0) return false;
    i += size;
  }
  return true;
}

std::string message_line(std::string_view text, std::size_t most) {
  if (text.size() <= most) return printable(text);
  const std::size_t head = character_start(text, most / 2);
  const std::size_t tail = character_start(text, text.size() - most / 2);
  return printable(text.substr(0, head)) + " … [" + std::to_string(tail - head) +
         " bytes left out] … " + printable(text.substr(tail));
}

std::string error_line(std::string_view message) {
  return "tvsolve: error: " + message_line(message) + "\n";
}

}  // namespace tvsolve
