#include "t2r/tools/interrupt.hpp"

#include <unistd.h>

namespace t2r::tools {

namespace {

// Lock-free atomics are the only state a handler may touch.
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

void on_signal(int sig) {
  g_signal.store(sig);
  g_requested.store(true);
  static const char k_message[] =
      "\nt2r: stopping after the running episodes (the journal keeps every finished one); interrupt again to stop "
      "at once\n";
  const ssize_t ignored = ::write(STDERR_FILENO, k_message, sizeof k_message - 1);  // async-signal-safe
  (void)ignored;
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_requested.store(false);
  g_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;  // one-shot: the second signal has its default action
  sigaction(SIGINT, &sa, &m_old_int);
  sigaction(SIGTERM, &sa, &m_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &m_old_int, nullptr);
  sigaction(SIGTERM, &m_old_term, nullptr);
}

const std::atomic<bool>& InterruptGuard::flag() const { return g_requested; }

int InterruptGuard::signal() const { return g_signal.load(); }

}  // namespace t2r::tools
