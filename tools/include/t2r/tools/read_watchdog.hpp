// `t2r plan --time-limit` and `--memory-limit` while the task is read. The readers never look at the clock, so a
// thread does: when the deadline passes, or the process's resident memory grows by more than the limit, before
// `finished()` is called, it calls `on_limit` (which prints the command's answer) and ends the process with the exit
// code that returns. Grounding and the search keep their own checks (engine::GroundingOptions, SearchOptions).
//
//   ReadWatchdog watch(deadline, limit_bytes, [&](ReadWatchdog::Limit l) { ...print...; return exit_no; });
//   auto problem = translators::load_problem(...);
//   watch.finished();  // from here on the limits are the grounding's and the search's
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>

namespace t2r::tools {

class ReadWatchdog {
 public:
  enum class Limit { Time, Memory };
  // No thread when neither limit is set (deadline max(), limit 0).
  ReadWatchdog(std::chrono::steady_clock::time_point deadline, std::size_t memory_limit_bytes,
               std::function<int(Limit)> on_limit);
  ~ReadWatchdog();  // finished()
  ReadWatchdog(const ReadWatchdog&) = delete;
  ReadWatchdog& operator=(const ReadWatchdog&) = delete;

  // Reading is over; once this returns, on_limit is never called.
  void finished();

 private:
  void watch();

  std::chrono::steady_clock::time_point m_deadline;
  std::size_t m_memory_limit_bytes;
  std::size_t m_memory_at_start = 0;
  std::function<int(Limit)> m_on_limit;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  bool m_finished = false;
  std::thread m_thread;
};

// The process's resident memory in bytes (/proc/self/statm); 0 when it cannot be read.
std::size_t resident_bytes();

}  // namespace t2r::tools
