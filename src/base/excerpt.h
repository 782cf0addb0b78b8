// A short excerpt of text that came from outside (a key, a value, a setting, an argument),
// for messages: an input of megabytes must not come back as a message of megabytes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace vtol::base {

// The length of an excerpt by default: room for any key of ours with a long prefix.
inline constexpr std::size_t kExcerptBytes = 80;

// `text` itself when it has at most `max` bytes; else its first bytes (never ending inside
// a UTF-8 character) and "... (N bytes)".
std::string Excerpt(std::string_view text, std::size_t max = kExcerptBytes);

// The excerpt in single quotes, as our messages quote keys (base::Quoted quotes paths):
// 'initial.mass_factor'.
std::string QuotedExcerpt(std::string_view text, std::size_t max = kExcerptBytes);

}  // namespace vtol::base
