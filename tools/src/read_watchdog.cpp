#include "t2r/tools/read_watchdog.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include <unistd.h>

namespace t2r::tools {

std::size_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long size = 0, resident = 0;
  const bool ok = std::fscanf(f, "%lu %lu", &size, &resident) == 2;
  std::fclose(f);
  return ok ? static_cast<std::size_t>(resident) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) : 0;
}

ReadWatchdog::ReadWatchdog(std::chrono::steady_clock::time_point deadline, std::size_t memory_limit_bytes,
                           std::function<int(Limit)> on_limit)
    : m_deadline(deadline), m_memory_limit_bytes(memory_limit_bytes), m_on_limit(std::move(on_limit)) {
  if (m_deadline == std::chrono::steady_clock::time_point::max() && m_memory_limit_bytes == 0) return;
  m_memory_at_start = resident_bytes();
  m_thread = std::thread([this] { watch(); });
}

ReadWatchdog::~ReadWatchdog() { finished(); }

void ReadWatchdog::finished() {
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_finished = true;
  }
  m_wake.notify_all();
  if (m_thread.joinable()) m_thread.join();
}

void ReadWatchdog::watch() {
  // Memory is sampled every 10 ms: a reader allocates far less than a limit's worth in that time.
  constexpr auto period = std::chrono::milliseconds(10);
  std::unique_lock<std::mutex> lock(m_mutex);
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    std::optional<Limit> hit;
    if (now >= m_deadline) hit = Limit::Time;
    if (!hit && m_memory_limit_bytes != 0) {
      const std::size_t rss = resident_bytes();
      if (rss > m_memory_at_start && rss - m_memory_at_start > m_memory_limit_bytes) hit = Limit::Memory;
    }
    if (hit) {
      // The lock is held: finished() cannot return, so the main thread is still reading and prints nothing.
      const int rc = m_on_limit(*hit);
      std::cout.flush();
      std::cerr.flush();
      std::_Exit(rc);
    }
    const auto wake = m_memory_limit_bytes != 0 ? std::min(m_deadline, now + period) : m_deadline;
    if (m_wake.wait_until(lock, wake, [this] { return m_finished; })) return;
  }
}

}  // namespace t2r::tools
