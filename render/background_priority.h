// The work that may wait: encoding and writing frames run below the renderers' priority.
//
// llvmpipe queues every context's scenes to one rasterizer per screen (its threads shared by
// all the renderers of a process), so a video is made no faster than that rasterizer draws.
// Where the writer thread and ffmpeg compete with it for the cores at the same priority,
// the rasterizer waits while they work; at a lower one they take the cores it leaves idle
// and fall behind only as far as their queues allow (docs/RENDER.md, "Performance").
#pragma once

#include <sys/types.h>

namespace vtol::render {

// How much lower, in nice levels: at 10 a thread gets ~1/10 of a core that normal work wants.
inline constexpr int kBackgroundNice = 10;

// Lowers the priority of the calling thread (0) or of the child process `pid` by
// kBackgroundNice (at most to nice 19). A failure changes nothing and is ignored: only speed
// depends on it.
void RunInBackground(pid_t pid = 0);

}  // namespace vtol::render
