// Text for one-line error messages: control characters escaped, long values
// (a 5000-digit rational, a 1 MB name) shown by their ends and their length.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace olc {

// \n, \r, \t as such, other control bytes as \xNN: a message stays one line.
inline std::string escape_control(std::string_view text) {
  static const char* const hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (u < 0x20 || u == 0x7f)
      out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    else
      out += c;
  }
  return out;
}

namespace detail {
// Moves a cut back off UTF-8 continuation bytes, so no character is split.
inline std::size_t utf8_boundary(std::string_view text, std::size_t cut) {
  while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xc0) == 0x80) --cut;
  return cut;
}
inline std::size_t utf8_length(std::string_view text) {
  std::size_t n = 0;
  for (char c : text) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
  return n;
}
}  // namespace detail

// `text` escaped; past `keep` bytes, its first and last few with its length:
// "123456789012345678901234567890...1234567890 (5000 characters)".
inline std::string shortened(std::string_view text, std::size_t keep = 40) {
  if (text.size() <= keep) return escape_control(text);
  const std::size_t head = detail::utf8_boundary(text, keep * 3 / 4);
  const std::size_t tail = detail::utf8_boundary(text, text.size() - keep / 4);
  return escape_control(text.substr(0, head)) + "..." + escape_control(text.substr(tail)) + " (" +
         std::to_string(detail::utf8_length(text)) + " characters)";
}

// A name as messages quote it: 'name', escaped and shortened.
// (Built by appending: GCC 12 warns falsely, -Wrestrict, on "'" + std::string&&.)
inline std::string quoted_name(std::string_view name) {
  std::string quoted(1, '\'');
  quoted += shortened(name);
  quoted += '\'';
  return quoted;
}

}  // namespace olc
