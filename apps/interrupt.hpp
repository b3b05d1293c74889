#pragma once
// Ctrl-C (SIGINT) and SIGTERM ask a long command to stop cleanly: the command polls
// interrupted(), finishes the files it can (complete rows only, written atomically) and
// says where it stopped. A second signal ends the process at once.

namespace wheelset::app {

void install_interrupt_handler();
bool interrupted() noexcept;

}  // namespace wheelset::app
