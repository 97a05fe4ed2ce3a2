#include "libsim/errors.hpp"

#include <sstream>

namespace libsim {

std::string LocatedMessage(const std::string& path, int line, const std::string& column,
                           const std::string& expected, const std::string& got) {
  // A stream rather than operator+ chains: g++ 12 raises a false -Wrestrict on the latter.
  std::ostringstream message;
  message << path;
  if (line > 0) message << ':' << line;
  message << ": ";
  if (!column.empty()) message << column << ": ";
  message << "expected " << expected << ", got " << got;
  return message.str();
}

std::string QuoteForMessage(std::string_view text, std::size_t max_bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  const std::string_view shown = text.substr(0, max_bytes);
  std::string quoted;
  quoted.reserve(shown.size() + 2);
  quoted += '\'';
  for (const char c : shown) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\\' || c == '\'') {
      quoted += '\\';
      quoted += c;
    } else if (byte >= 0x20 && byte < 0x7f) {
      quoted += c;
    } else {
      quoted += "\\x";
      quoted += kHex[byte >> 4];
      quoted += kHex[byte & 0x0f];
    }
  }
  if (shown.size() < text.size()) {
    quoted += "...' (";
    quoted += std::to_string(text.size());
    quoted += " bytes)";
  } else {
    quoted += '\'';
  }
  return quoted;
}

}  // namespace libsim
