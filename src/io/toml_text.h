// Every TOML text vtolsim reads is parsed here, its shape checked before toml++ sees it. Debian's
// toml++ 3.3 recurses once per part of a dotted key and per level of nested arrays and inline
// tables, so a key of 50,000 parts (`a.a.a... = 1`) or 50,000 nested brackets overflows the stack
// (SIGSEGV). No vtolsim file needs more than a few of either.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string_view>

namespace vtol::io {

inline constexpr int kMaxTomlKeyParts = 8;  // vehicle.fcs.k_vz has 3; [[gust]] keys 3
inline constexpr int kMaxTomlNesting = 8;   // nested [ and { in a value or header

// Throws InputError naming `origin` and the line when a key (a header's or a key/value
// pair's) has more than kMaxTomlKeyParts parts or brackets nest deeper than kMaxTomlNesting,
// strings and comments left out of the count.
void CheckTomlShape(std::string_view text, const std::filesystem::path& origin);

// The text checked so, then parsed; a syntax error throws InputError naming `origin` and the
// line ("malformed TOML: ...").
toml::table ParseTomlText(std::string_view text, const std::filesystem::path& origin);

}  // namespace vtol::io
