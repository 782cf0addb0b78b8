// RunInBackground (background_priority.h): the calling thread alone, or a child process,
// ten nice levels lower, never past 19.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <thread>

#include "process_helpers.h"
#include "render/background_priority.h"

namespace vtol::render {
namespace {

int NiceOf(pid_t id) {
  errno = 0;
  const int nice = ::getpriority(PRIO_PROCESS, static_cast<id_t>(id));
  EXPECT_EQ(errno, 0);
  return nice;
}

TEST(BackgroundPriority, LowersTheCallingThreadOnly) {
  const int mine = NiceOf(::gettid());
  int before = 0, after = 0, again = 0;
  std::thread([&] {
    before = NiceOf(::gettid());
    RunInBackground();
    after = NiceOf(::gettid());
    RunInBackground();  // from 10 levels down, 10 more would pass 19
    again = NiceOf(::gettid());
  }).join();
  EXPECT_EQ(before, mine);
  EXPECT_EQ(after, std::min(mine + kBackgroundNice, 19));
  EXPECT_EQ(again, std::min(mine + 2 * kBackgroundNice, 19));
  EXPECT_EQ(NiceOf(::gettid()), mine);  // this thread, the test's, is as it was
}

TEST(BackgroundPriority, LowersAChildProcess) {
  const pid_t child = testing_support::Start("/bin/sleep", {"30"}, ".");
  ASSERT_GT(child, 0);
  const int before = NiceOf(child);
  RunInBackground(child);
  EXPECT_EQ(NiceOf(child), std::min(before + kBackgroundNice, 19));
  ::kill(child, SIGKILL);
  testing_support::Wait(child);
}

}  // namespace
}  // namespace vtol::render
