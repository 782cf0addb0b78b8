#include "base/excerpt.h"

namespace vtol::base {

std::string Excerpt(std::string_view text, std::size_t max) {
  if (text.size() <= max) return std::string(text);
  std::size_t end = max;
  // Back off the continuation bytes (10xxxxxx) of a character cut in two.
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  std::string out(text.substr(0, end));
  out += "... (";
  out += std::to_string(text.size());
  out += " bytes)";
  return out;
}

std::string QuotedExcerpt(std::string_view text, std::size_t max) {
  std::string out = "'";
  out += Excerpt(text, max);
  out += '\'';
  return out;
}

}  // namespace vtol::base
