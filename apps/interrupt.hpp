#pragma once
// Ctrl-C (SIGINT) and SIGTERM ask a long command to stop cleanly: the command polls
// interrupted(), finishes the files it can (complete rows only, written atomically) and
// says where it stopped. A second signal ends the process at once.

#include <atomic>

namespace wheelset::app {

void install_interrupt_handler();
bool interrupted() noexcept;
// The flag itself, for the analyses' stop options (AttractorOptions::stop and the like),
// which poll it inside their integration loops.
const std::atomic<bool>& interrupt_flag() noexcept;

}  // namespace wheelset::app
