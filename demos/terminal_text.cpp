#include "terminal_text.h"

#include <cstdio>

namespace tumble::demos {
namespace {

void appendEscape(std::string& out, const char* format, unsigned value) {
  char buffer[16];  // a backslash, a letter and up to eight hex digits, with room to spare
  std::snprintf(buffer, sizeof buffer, format, value);
  out += buffer;
}

// The length of the UTF-8 sequence starting at `text[i]` and its code point, or 0 when the bytes
// there are not one well-formed sequence (overlong forms and surrogates included).
std::size_t decodeUtf8(std::string_view text, std::size_t i, char32_t& codePoint) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned lead = byte(0);
  std::size_t length = 0;
  if (lead >= 0xC2 && lead <= 0xDF) length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF) length = 3;
  else if (lead >= 0xF0 && lead <= 0xF4) length = 4;
  else return 0;
  // The smallest code point each length may carry: anything below was written overlong.
  constexpr char32_t kMinimum[] = {0, 0, 0x80, 0x800, 0x10000};
  const char32_t minimum = kMinimum[length];
  codePoint = lead & (0x7Fu >> length);
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xC0) != 0x80) return 0;
    codePoint = (codePoint << 6) | (byte(k) & 0x3F);
  }
  if (codePoint < minimum || codePoint > 0x10FFFF) return 0;
  if (codePoint >= 0xD800 && codePoint <= 0xDFFF) return 0;
  return length;
}

// C1 controls (CSI among them) act on terminals as ESC sequences do; the bidirectional
// embeddings, overrides and isolates make a name read as something it is not.
bool hiddenControl(char32_t c) {
  return (c >= 0x80 && c <= 0x9F) || (c >= 0x202A && c <= 0x202E) || (c >= 0x2066 && c <= 0x2069);
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte == '\\') {
      out += "\\\\";
      ++i;
    } else if (byte < 0x20 || byte == 0x7F) {
      appendEscape(out, "\\x%02x", byte);
      ++i;
    } else if (byte < 0x80) {
      out += char(byte);
      ++i;
    } else {
      char32_t codePoint = 0;
      const std::size_t length = decodeUtf8(text, i, codePoint);
      if (length == 0) {
        appendEscape(out, "\\x%02x", byte);
        ++i;
      } else {
        if (hiddenControl(codePoint)) appendEscape(out, "\\u%04x", unsigned(codePoint));
        else out.append(text.substr(i, length));
        i += length;
      }
    }
  }
  return out;
}

}  // namespace tumble::demos
