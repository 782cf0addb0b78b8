// Reading back what `vtolsim report` wrote, for the tests: the page's tags, its tables'
// cells and its data: URIs decoded, by a decoder of the test's own (not the writer's).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace vtol::test {

// The names of every tag opened or closed in `html`, lower-cased ("!doctype", "/p", "img").
std::vector<std::string> TagNames(const std::string& html);

// The rows of the <table class="CLASS"> of `html` (the first), each row's <th> and <td>
// texts with the five character references undone.
std::vector<std::vector<std::string>> TableRows(const std::string& html,
                                                const std::string& css_class);

// Each <img alt="ALT" src="data:image/svg+xml;base64,DATA">'s alt (references undone) and
// its DATA decoded.
std::map<std::string, std::string> InlinedImages(const std::string& html);

// RFC 4648 base64 decoded; throws std::runtime_error on a character outside the alphabet.
std::string DecodeBase64(const std::string& text);

// The JSON pointer of a summary table's key: "terminal.dh_m" is "/terminal/dh_m",
// "warnings[0]" is "/warnings/0" (the keys of summary.json hold no '.', '[' or '/').
std::string JsonPointerOf(const std::string& key);

// `text` with &amp; &lt; &gt; &quot; &#39; undone.
std::string Unescape(std::string text);

}  // namespace vtol::test
