// The renderer is a program of its own, vtolsim-render, beside vtolsim: the commands that
// draw no frames then start without loading OSMesa, LLVM and assimp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vtol::cli {

// Where vtolsim-render is: beside the running executable.
std::filesystem::path RendererPath();

// `vtolsim render ...`: becomes vtolsim-render with the same arguments (exec; returns only
// if that fails, with exit code 2 and a message).
int ExecRenderer(int argc, char** argv);

// `vtolsim run --video`: renders the staged run directory into `video` (a staged path
// the caller commits) with the video's options as vtolsim-render's arguments
// (VideoArgs::Arguments, cli/video_args.h), and waits. Throws InputError if the renderer
// refused its input, base::OutputFailed if it failed.
void RenderStagedRun(const std::filesystem::path& run_dir, const std::filesystem::path& video,
                     const std::vector<std::string>& options);

}  // namespace vtol::cli
