// What vtolsim agrees to read: regular files of a bounded size. A FIFO or a device given as a
// scene (/dev/zero, a named pipe) would block or read forever, and a file of gigabytes would
// be read whole into memory before any parser could say it is not a scene.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

namespace vtol::base {

// The largest text input read whole: scene, vehicle and study spec files, study records.
// The largest shipped one is under 10 KB.
inline constexpr std::uintmax_t kMaxTextFileBytes = 4u << 20;  // 4 MiB
// The largest table or log read (trim tables, cases.csv, a log.csv of sim/scene.h's most
// rows, 4e6, at about 400 bytes a row). One byte short of 2 GiB, so that a file of nothing
// but line breaks keeps a reader's int line numbers in range.
inline constexpr std::uintmax_t kMaxTableFileBytes = (std::uintmax_t{2} << 30) - 1;
// The longest line of a table read a line at a time (base/line_reader.h): a row of a
// study's cases.csv holds a field per swept or sampled input and per result, a few KB even
// for hundreds of columns.
inline constexpr std::size_t kMaxTableLineBytes = std::size_t{1} << 20;

// Throws InputError naming the file unless it is a regular file (after links) of at most
// max_bytes: "PATH: the WHAT is a FIFO, not a regular file", "... is N bytes; vtolsim reads
// WHATs of at most M bytes". Looks without opening, so a FIFO never blocks it.
void CheckInputFile(const std::filesystem::path& path, std::string_view what,
                    std::uintmax_t max_bytes);

// Throws InputError "PATH: the WHAT is SIZE bytes; vtolsim reads one of at most MAX bytes"
// ("more than MAX bytes" without a size: what a reader found while reading).
[[noreturn]] void RefuseTooLarge(const std::filesystem::path& path, std::string_view what,
                                 std::uintmax_t max_bytes,
                                 std::optional<std::uintmax_t> size = std::nullopt);

// `path` opened for reading after CheckInputFile's checks, which are made again on what was
// opened (a file swapped in between is not read; a FIFO swapped in cannot block the open).
// Throws InputError as CheckInputFile does, or "cannot open the WHAT (reason)". A reader
// still bounds what it reads: a file may grow, and some (/proc's) say they are empty.
using InputFile = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;
InputFile OpenInputFile(const std::filesystem::path& path, std::string_view what,
                        std::uintmax_t max_bytes);

}  // namespace vtol::base
