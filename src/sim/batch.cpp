#include "sim/batch.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace vtol::sim {

std::vector<RunResult> RunScenes(const SimModel& model, const std::vector<SceneDef>& scenes,
                                 int jobs, const RunOptions& options) {
  std::vector<RunResult> results(scenes.size());
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::min<std::size_t>(scenes.size(), jobs > 0 ? static_cast<std::size_t>(jobs) : cores);
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (std::size_t i = next++; i < scenes.size() && !failed; i = next++) {
      try {
        results[i] = RunScene(model, scenes[i], options);
      } catch (...) {
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace vtol::sim
