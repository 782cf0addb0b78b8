// Writing a file where every byte is accounted for: each write(2), the fsync and the close
// are checked, so a full disk is an error and never a short file that looks complete.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace vtol::base {

// Creates (or truncates) `path` and writes `bytes`; fsyncs and closes it. Throws
// OutputFailed naming the path and the system's reason.
void WriteWholeFile(const std::filesystem::path& path, std::string_view bytes);

// Flushes a file that another program wrote (gnuplot, ffmpeg) to the disk before it is
// renamed into place; throws OutputFailed.
void SyncFile(const std::filesystem::path& path);

// The system's message for errno `error`, e.g. "No space left on device".
std::string SystemMessage(int error);

}  // namespace vtol::base
