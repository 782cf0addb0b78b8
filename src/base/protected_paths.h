// Directories that are never an output directory, whatever is in them and with --force:
// '/', the home directory, and the current directory or any directory above it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace vtol::base {

// Why `absolute_dir` (absolute, symlinks resolved) may not be an output directory, or
// nullopt when it may.
std::optional<std::string> WhyProtected(const std::filesystem::path& absolute_dir);

}  // namespace vtol::base
