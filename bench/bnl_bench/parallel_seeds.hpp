#pragma once
/// Runs one function per seed index on a few threads, with a progress line. Results are stored by
/// index by the caller, so the output never depends on the thread count or the scheduling.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace swarm::bench {

/// Calls run(k, &work_done) for k = 0 .. count-1 on min(threads, count) threads. run adds its
/// units of work (e.g. steps) to work_done as it goes; when show_progress, a line
/// "label: i/count seeds done, p% of work" is redrawn on stderr every 200 ms (total_work units in
/// all). The first exception thrown by any run is rethrown after every thread has finished.
void RunSeedsInParallel(int count, int threads, bool show_progress, const std::string& label,
                        double total_work,
                        const std::function<void(int, std::atomic<std::uint64_t>*)>& run);

/// True for "on", or "auto" when stderr is a terminal.
bool ProgressWanted(const std::string& mode);

/// The training runs of `bnl-bench mdp` and `control`: run_one(seed, &steps_done) for the seeds
/// o.seed_offset .. o.seed_offset + o.seeds - 1 on o.threads threads, with the progress line
/// "<algo> <env>" (o.progress) over o.steps steps per seed. Results in seed order.
template <class Run, class Options, class RunOne>
std::vector<Run> RunEverySeed(const Options& o, RunOne&& run_one) {
  std::vector<Run> runs(static_cast<std::size_t>(o.seeds));
  RunSeedsInParallel(o.seeds, o.threads, ProgressWanted(o.progress), o.algo + " " + o.env,
                     static_cast<double>(o.steps) * o.seeds,
                     [&](int k, std::atomic<std::uint64_t>* steps_done) {
                       runs[static_cast<std::size_t>(k)] =
                           run_one(static_cast<std::uint64_t>(o.seed_offset + k), steps_done);
                     });
  return runs;
}

}  // namespace swarm::bench
