#include "interrupt.hpp"

#include <atomic>
#include <csignal>

namespace wheelset::app {

namespace {
std::atomic<bool> g_interrupted{false};

extern "C" void on_signal(int sig) {
  if (g_interrupted.exchange(true)) {
    std::signal(sig, SIG_DFL);  // second signal: stop now
    std::raise(sig);
  }
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupted() noexcept { return g_interrupted.load(std::memory_order_relaxed); }

const std::atomic<bool>& interrupt_flag() noexcept { return g_interrupted; }

}  // namespace wheelset::app
