#include "render/background_priority.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace vtol::render {

void RunInBackground(pid_t pid) {
  // On Linux the nice value belongs to a thread: PRIO_PROCESS with a thread's id sets that
  // thread alone, with a process's id its main thread (a child not yet running others).
  const auto who = static_cast<id_t>(pid == 0 ? ::gettid() : pid);
  errno = 0;
  const int nice = ::getpriority(PRIO_PROCESS, who);  // -1 is a valid value: errno tells
  if (errno != 0) return;
  ::setpriority(PRIO_PROCESS, who, std::min(nice + kBackgroundNice, 19));
}

}  // namespace vtol::render
