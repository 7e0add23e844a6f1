// Text from a user or a file, made safe to show on one line: in an error message, a
// figure's title. A name such as "x\rtvsolve: completed" or one holding ESC sequences
// would otherwise rewrite the terminal line it is printed on and pass for another message;
// a 50 MB name would be echoed whole.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace tvsolve {

// `text` with every byte that is not a printable character escaped: \n, \r, \t, other C0
// bytes and DEL as \xHH, the C1 controls and the Unicode format controls that reorder or
// hide text (U+2028, U+2029, U+200B..U+200F, U+202A..U+202E, U+2066..U+2069, U+FEFF) as
// \u{HHHH}, and each byte of invalid UTF-8 as \xHH. The result is valid UTF-8 and holds no
// control character; printable text (ASCII and valid UTF-8 beyond) is kept as it is.
std::string printable(std::string_view text);

// True when `text` is valid UTF-8 (no overlong form, surrogate, or code point past U+10FFFF).
bool valid_utf8(std::string_view text);

// The longest message line shown whole, in bytes of `text`.
constexpr std::size_t kMessageBytes = 2000;

// printable(text), and when `text` is longer than `most` bytes its first and last
// `most` / 2 (cut between characters) around "… [N bytes left out] …", so that what
// the message says about the text, at its end, is still shown.
std::string message_line(std::string_view text, std::size_t most = kMessageBytes);

// "tvsolve: error: " + message_line(message) + "\n": the one form of every error line
// the tool prints.
std::string error_line(std::string_view message);

}  // namespace tvsolve
