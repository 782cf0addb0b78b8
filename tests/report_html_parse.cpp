#include "report_html_parse.h"

#include <cctype>
#include <stdexcept>

namespace vtol::test {

std::vector<std::string> TagNames(const std::string& html) {
  std::vector<std::string> names;
  for (std::size_t at = html.find('<'); at != std::string::npos; at = html.find('<', at + 1)) {
    std::size_t end = at + 1;
    if (end < html.size() && (html[end] == '/' || html[end] == '!')) ++end;
    while (end < html.size() && std::isalnum(static_cast<unsigned char>(html[end]))) ++end;
    std::string name = html.substr(at + 1, end - at - 1);
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    names.push_back(name);
  }
  return names;
}

std::string JsonPointerOf(const std::string& key) {
  std::string pointer(1, '/');
  for (const char c : key) {
    if (c == '.' || c == '[') {
      pointer += '/';
    } else if (c != ']') {
      pointer += c;
    }
  }
  return pointer;
}

std::string Unescape(std::string text) {
  static const std::vector<std::pair<std::string, std::string>> refs = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [ref, c] : refs) {
    for (std::size_t at = text.find(ref); at != std::string::npos; at = text.find(ref, at + 1)) {
      text.replace(at, ref.size(), c);
    }
  }
  return text;
}

namespace {

// The text between `open` and the next `close` from *at on, moving *at past it; false when
// there is none before `limit`.
bool NextBetween(const std::string& text, const std::string& open, const std::string& close,
                 std::size_t limit, std::size_t* at, std::string* between) {
  const std::size_t begin = text.find(open, *at);
  if (begin == std::string::npos || begin >= limit) return false;
  const std::size_t end = text.find(close, begin + open.size());
  if (end == std::string::npos || end > limit) return false;
  *between = text.substr(begin + open.size(), end - begin - open.size());
  *at = end + close.size();
  return true;
}

}  // namespace

std::vector<std::vector<std::string>> TableRows(const std::string& html,
                                                const std::string& css_class) {
  const std::size_t start = html.find("<table class=\"" + css_class + "\">");
  if (start == std::string::npos) return {};
  const std::size_t end = html.find("</table>", start);
  std::vector<std::vector<std::string>> rows;
  std::string row;
  for (std::size_t at = start; NextBetween(html, "<tr>", "</tr>", end, &at, &row);) {
    std::vector<std::string> texts;
    for (std::size_t c = 0; c < row.size();) {
      const std::size_t open = row.find("<t", c);
      if (open == std::string::npos) break;
      const std::size_t content = row.find('>', open) + 1;
      const std::size_t close = row.find("</t", content);
      texts.push_back(Unescape(row.substr(content, close - content)));
      c = close + 3;
    }
    rows.push_back(texts);
  }
  return rows;
}

std::map<std::string, std::string> InlinedImages(const std::string& html) {
  std::map<std::string, std::string> images;
  std::string attributes;
  for (std::size_t at = 0; NextBetween(html, "<img ", ">", html.size(), &at, &attributes);) {
    const std::string alt_open = "alt=\"", src_open = "src=\"data:image/svg+xml;base64,";
    const std::size_t alt = attributes.find(alt_open), src = attributes.find(src_open);
    if (alt == std::string::npos || src == std::string::npos) continue;
    const std::size_t alt_end = attributes.find('"', alt + alt_open.size());
    const std::size_t src_end = attributes.find('"', src + src_open.size());
    images[Unescape(attributes.substr(alt + alt_open.size(), alt_end - alt - alt_open.size()))] =
        DecodeBase64(attributes.substr(src + src_open.size(), src_end - src - src_open.size()));
  }
  return images;
}

std::string DecodeBase64(const std::string& text) {
  std::string out;
  unsigned int bits = 0;
  int count = 0;
  for (const char c : text) {
    int v = 0;
    if (c >= 'A' && c <= 'Z') {
      v = c - 'A';
    } else if (c >= 'a' && c <= 'z') {
      v = c - 'a' + 26;
    } else if (c >= '0' && c <= '9') {
      v = c - '0' + 52;
    } else if (c == '+') {
      v = 62;
    } else if (c == '/') {
      v = 63;
    } else if (c == '=') {
      break;
    } else {
      throw std::runtime_error("not base64");
    }
    bits = (bits << 6) | static_cast<unsigned int>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xFF);
    }
  }
  return out;
}

}  // namespace vtol::test
