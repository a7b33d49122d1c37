// SIGINT and SIGTERM during a long run (`t2r bench`): the first one sets a flag the run polls between episodes and
// says so on stderr; the default action comes back at once, so a second one ends the process immediately. A command
// that was interrupted exits 128 + the signal (130 for SIGINT, 143 for SIGTERM), as shells report it.
//
//   tools::InterruptGuard interrupt;      // for the command's lifetime; one at a time
//   options.interrupt = &interrupt.flag();
//   ... run ...
//   if (interrupt.signal()) return tools::InterruptGuard::exit_code(interrupt.signal());
#pragma once

#include <atomic>
#include <csignal>

namespace t2r::tools {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();  // the previous handlers come back
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  const std::atomic<bool>& flag() const;
  int signal() const;  // 0 while none came, else SIGINT or SIGTERM
  static int exit_code(int sig) { return 128 + sig; }

 private:
  struct sigaction m_old_int {};
  struct sigaction m_old_term {};
};

}  // namespace t2r::tools
