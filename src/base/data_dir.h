// Where vtolsim's shipped data is: tables/, scenes/ and assets/ under one directory,
// found relative to the running program, so that nothing about the source tree is compiled
// in. The build tree is laid out like an installed prefix (build/bin beside
// build/share/vtolsim, a link to the source root), so both find it the same way.
#pragma once

#include <filesystem>

namespace vtol::base {

// `share/vtolsim` beside the directory of the running executable (/proc/self/exe):
// <prefix>/bin/vtolsim -> <prefix>/share/vtolsim.
std::filesystem::path ShippedDataDir();

// For a program that is not vtolsim's own executable (the Python extension, loaded into
// python3): where its shipped data is instead. Set once, before any other call.
void SetShippedDataDir(const std::filesystem::path& dir);

// $VTOLSIM_DATA if set and not empty, else ShippedDataDir().
std::filesystem::path DefaultDataDir();

}  // namespace vtol::base
