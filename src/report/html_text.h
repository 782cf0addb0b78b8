// Text made safe for an HTML page: every text that `vtolsim report` takes from a directory's
// files (a scene's name, a file name, a summary's strings) passes EscapeHtml before it is
// part of the page, so no file can add markup or script to it (docs/REPORT.md).
#pragma once

#include <string>
#include <string_view>

namespace vtol::report {

// `text` for an element's content or a quoted attribute value: & < > " ' as character
// references; bytes that are not valid UTF-8 and control characters other than tab, line
// feed and carriage return as U+FFFD, so the page is valid UTF-8 whatever the file held.
std::string EscapeHtml(std::string_view text);

// RFC 4648 base64 (with padding) of `bytes`, for data: URIs.
std::string Base64(std::string_view bytes);

// A file name as a relative URL path: every byte but RFC 3986's unreserved ones
// (A-Z a-z 0-9 - . _ ~) percent-encoded, so "a b:c.mp4" stays one relative file name
// ("a%20b%3Ac.mp4") and can never become a scheme or another path.
std::string PercentEncodeFileName(std::string_view name);

}  // namespace vtol::report
