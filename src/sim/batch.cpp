#include "sim/batch.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <thread>

#include "base/input_error.h"

namespace vtol::sim {
namespace {

// Calls run(i) for every i < n on `jobs` workers (<= 0: one per core), each taking the next
// index as it finishes one; stops handing out indices once `stop` is set.
void ForEachIndex(std::size_t n, int jobs, const std::atomic<bool>& stop,
                  const std::function<void(std::size_t)>& run) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
      std::min<std::size_t>(n, jobs > 0 ? static_cast<std::size_t>(jobs) : cores);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < n && !stop; i = next++) run(i);
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
}

}  // namespace

std::vector<RunResult> RunScenes(const SimModel& model, const std::vector<SceneDef>& scenes,
                                 int jobs, const RunOptions& options) {
  return RunScenes(std::vector<const SimModel*>(scenes.size(), &model), scenes, jobs, options);
}

std::vector<RunResult> RunScenes(const std::vector<const SimModel*>& models,
                                 const std::vector<SceneDef>& scenes, int jobs,
                                 const RunOptions& options) {
  std::vector<RunResult> results(scenes.size());
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  ForEachIndex(scenes.size(), jobs, failed, [&](std::size_t i) {
    try {
      results[i] = RunScene(*models.at(i), scenes[i], options);
    } catch (...) {
      if (!failed.exchange(true)) error = std::current_exception();
    }
  });
  if (error) std::rethrow_exception(error);
  return results;
}

std::vector<TriedRun> TryRunScenes(const SimModel& model, const std::vector<SceneDef>& scenes,
                                   int jobs, const RunOptions& options) {
  std::vector<TriedRun> runs(scenes.size());
  const std::atomic<bool> never{false};
  ForEachIndex(scenes.size(), jobs, never, [&](std::size_t i) {
    try {
      runs[i].result = RunScene(model, scenes[i], options);
    } catch (const InputError& e) {
      runs[i] = {std::nullopt, true, e.what()};
    } catch (const std::exception& e) {
      runs[i] = {std::nullopt, false, e.what()};
    }
  });
  return runs;
}

}  // namespace vtol::sim
