#include "io/toml_text.h"

#include <algorithm>
#include <string>

#include "base/excerpt.h"
#include "base/input_error.h"

namespace vtol::io {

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
      // A string, basic or literal, skipped whole: on one line (an unclosed one ends there,
      // for toml++ to refuse), or in three quotes over many lines, which up to two more
      // quotes may end (''' a'''' is the text " a'").
      const bool multi = text.substr(i, 3) == std::string(3, c);
      const std::string close = multi ? std::string(3, c) : std::string(1, c);
      std::size_t j = i + close.size();
      while (j < text.size() && text.substr(j, close.size()) != close) {
        if (!multi && text[j] == '\n') break;
        // An escaped character, the quote included (a one-line string's newline ends it).
        if (text[j] == '\\' && c == '"' && (multi || text.substr(j + 1, 1) != "\n")) ++j;
        if (j < text.size() && text[j] == '\n') ++line;
        ++j;
      }
      if (j >= text.size() || text[j] == '\n') {
        i = j - 1;  // the loop counts the newline that ended an unclosed string
        continue;
      }
      j += close.size();
      for (int extra = 0; multi && extra < 2 && j < text.size() && text[j] == c; ++extra) ++j;
      i = j - 1;
    } else if (c == '[' || c == '{') {
      key_parts = 1;  // a header's key, or an array's or inline table's first value or key
      if (++depth > kMaxTomlNesting) {
        refuse("brackets nest deeper than " + std::to_string(kMaxTomlNesting) +
               " levels; no vtolsim file needs that many");
      }
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    } else if (c == '=' || c == ',') {
      key_parts = 1;  // a value begins, or the next value or key
    } else if (c == '.') {
      // Every dot outside a string counts, between key parts and in a number or a date
      // (which have one), so that no key of digits (1.1.1... = 1) escapes the count.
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
