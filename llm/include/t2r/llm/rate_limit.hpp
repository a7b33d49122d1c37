// RateLimiter: a requests-per-minute limit and a concurrency cap shared by every request of a run.
//
// Overview: benchmark runs send many requests from several threads; providers throttle by requests per minute and
// local servers by how many requests they serve at once. Each HTTP attempt holds a Permit while it is on the wire:
//
//   auto limiter = std::make_shared<t2r::llm::RateLimiter>(RateLimits{.requests_per_minute = 60, .max_concurrency =
//   4});
//   {
//     auto permit = limiter->acquire();  // waits for a free slot and for the next start time
//     send();
//   }                                    // the slot is free again
//
// Starts are spaced evenly (60 / rpm seconds apart) rather than allowed in bursts, so a run never exceeds the limit
// in any window. Thread-safe.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace t2r::llm {

struct RateLimits {
  double requests_per_minute = 0.0;  // <= 0: unlimited
  int max_concurrency = 0;           // <= 0: unlimited
};

class RateLimiter {
 public:
  class Permit {
   public:
    Permit() = default;
    explicit Permit(RateLimiter* owner) : m_owner(owner) {}
    Permit(Permit&& other) noexcept : m_owner(other.m_owner) { other.m_owner = nullptr; }
    Permit& operator=(Permit&& other) noexcept;
    Permit(const Permit&) = delete;
    Permit& operator=(const Permit&) = delete;
    ~Permit() { release(); }
    void release();

   private:
    RateLimiter* m_owner = nullptr;
  };

  explicit RateLimiter(RateLimits limits);

  Permit acquire();
  const RateLimits& limits() const { return m_limits; }
  // The most permits that were out at the same time, for tests and reports.
  int peak_concurrency() const;

 private:
  void release_slot();

  RateLimits m_limits;
  std::chrono::steady_clock::duration m_interval{0};
  mutable std::mutex m_mutex;
  std::condition_variable m_slot_free;
  int m_in_flight = 0;
  int m_peak = 0;
  std::chrono::steady_clock::time_point m_next_start{};
};

}  // namespace t2r::llm
