#include "io/toml_text.h"

#include <cctype>
#include <string>

#include "base/excerpt.h"
#include "base/input_error.h"

namespace vtol::io {
namespace {

bool IsDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

}  // namespace

void CheckTomlShape(std::string_view text, const std::filesystem::path& origin) {
  int line = 1, depth = 0, key_parts = 1;
  const auto refuse = [&](const std::string& what) { throw InputError(origin, line, what); };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      key_parts = 1;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;  // to the end of the line
    } else if (c == '"' || c == '\'') {
      // A string, basic or literal, on one line or three quotes over many: skipped whole.
      const bool multi = text.substr(i, 3) == std::string(3, c);
      const std::string close = multi ? std::string(3, c) : std::string(1, c);
      std::size_t j = i + close.size();
      while (j < text.size() && text.substr(j, close.size()) != close) {
        if (text[j] == '\\' && c == '"') ++j;  // an escaped character, the quote included
        if (j < text.size() && text[j] == '\n') ++line;
        ++j;
      }
      i = j + close.size() - 1;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxTomlNesting) {
        refuse("brackets nest deeper than " + std::to_string(kMaxTomlNesting) +
               " levels; no vtolsim file needs that many");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == '.' &&
               !(i > 0 && IsDigit(text[i - 1]) && i + 1 < text.size() && IsDigit(text[i + 1]))) {
      // A dot between two digits is a number's; any other outside a string joins key parts.
      if (++key_parts > kMaxTomlKeyParts) {
        refuse("a key of more than " + std::to_string(kMaxTomlKeyParts) +
               " dotted parts; vtolsim's keys have at most 3");
      }
    }
  }
}

toml::table ParseTomlText(std::string_view text, const std::filesystem::path& origin) {
  CheckTomlShape(text, origin);
  try {
    return toml::parse(text, origin.string());
  } catch (const toml::parse_error& e) {
    throw InputError(origin, static_cast<int>(e.source().begin.line),
                     "malformed TOML: " + base::Excerpt(e.description(), 200));
  }
}

}  // namespace vtol::io
