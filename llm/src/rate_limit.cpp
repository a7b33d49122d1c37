#include "t2r/llm/rate_limit.hpp"

#include <algorithm>
#include <thread>

namespace t2r::llm {

RateLimiter::Permit& RateLimiter::Permit::operator=(Permit&& other) noexcept {
  if (this != &other) {
    release();
    m_owner = other.m_owner;
    other.m_owner = nullptr;
  }
  return *this;
}

void RateLimiter::Permit::release() {
  if (m_owner) m_owner->release_slot();
  m_owner = nullptr;
}

RateLimiter::RateLimiter(RateLimits limits) : m_limits(limits) {
  if (m_limits.requests_per_minute > 0)
    m_interval = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(60.0 / m_limits.requests_per_minute));
}

RateLimiter::Permit RateLimiter::acquire() {
  std::chrono::steady_clock::time_point start;
  {
    std::unique_lock lock(m_mutex);
    if (m_limits.max_concurrency > 0) m_slot_free.wait(lock, [&] { return m_in_flight < m_limits.max_concurrency; });
    ++m_in_flight;
    m_peak = std::max(m_peak, m_in_flight);
    // Reserving the start time under the lock gives each waiter its own slot in the schedule.
    auto now = std::chrono::steady_clock::now();
    start = std::max(now, m_next_start);
    if (m_interval.count() > 0) m_next_start = start + m_interval;
  }
  std::this_thread::sleep_until(start);
  return Permit(this);
}

int RateLimiter::peak_concurrency() const {
  std::lock_guard lock(m_mutex);
  return m_peak;
}

void RateLimiter::release_slot() {
  {
    std::lock_guard lock(m_mutex);
    --m_in_flight;
  }
  m_slot_free.notify_one();
}

}  // namespace t2r::llm
