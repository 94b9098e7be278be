#include "tethersim/scenario/input_error.h"

#include <cstdio>

namespace tethersim {

std::string Origin::ToString() const {
  std::string s = source;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  return s;
}

namespace {

// The length of the valid UTF-8 sequence starting at s[i] (no overlongs, no
// surrogates, at most U+10FFFF), or 0 if there is none.
std::size_t Utf8Length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

std::string Compose(const Origin& origin, const std::string& key, const std::string& problem) {
  std::string msg;
  const std::pair<std::string, std::size_t> parts[] = {
      {origin.ToString(), 240}, {key, 120}, {problem, 640}};
  for (const auto& [part, limit] : parts) {
    if (part.empty()) continue;
    if (!msg.empty()) msg.append(": ");
    msg.append(ShowValue(part, limit));
  }
  return msg;
}

}  // namespace

std::string ShowValue(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < max_chars;) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = Utf8Length(text, i);
    if (n == 1 && c >= 0x20 && c != 0x7F) {
      out += text[i];
    } else if (n > 1 && !(c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0)) {
      out.append(text, i, n);  // a UTF-8 character that is not a C1 control
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
    i += n > 1 ? n : 1;
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::size_t Utf8PrefixLength(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t n = Utf8Length(text, i);
    if (n == 0) break;
    i += n;
  }
  return i;
}

InputError::InputError(const Origin& origin, const std::string& key, const std::string& problem)
    : std::runtime_error(Compose(origin, key, problem)) {}

}  // namespace tethersim
