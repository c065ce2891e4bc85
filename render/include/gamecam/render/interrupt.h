// Interrupts of a run: SIGINT / SIGTERM ask it to stop after its current frame; a second signal
// removes the registered temporary files, kills and reaps the registered child processes and
// exits at once (128 + signal).
#pragma once

#include <string>
#include <sys/types.h>

namespace gamecam::render {

/// While alive, SIGINT and SIGTERM are caught: the first sets interruptSignal() (the frame loop
/// polls it and stops after the frame it is in) and says so on stderr; a second one removes
/// every registered temporary file, SIGKILLs and reaps every registered child, and _exit()s with
/// 128 + its number. Destroying it restores the previous handlers. One at a time per process.
class InterruptHandling {
 public:
  InterruptHandling();
  ~InterruptHandling();
  InterruptHandling(const InterruptHandling&) = delete;
  InterruptHandling& operator=(const InterruptHandling&) = delete;
};

/// The first SIGINT / SIGTERM caught since InterruptHandling began, or 0.
int interruptSignal();
/// "SIGINT", "SIGTERM", or "signal N".
std::string signalName(int signal);

/// Registers a temporary file for removal by a second signal; returns a handle for
/// unregisterTemporaryFile (-1 when every slot is taken or the path is too long: not covered).
int registerTemporaryFile(const std::string& path);
/// Forgets a registered file (renamed into place or removed); -1 is ignored.
void unregisterTemporaryFile(int handle);
/// Registers a child process a second signal kills and reaps; returns a handle or -1.
int registerChildProcess(pid_t pid);
/// Forgets a registered child (reaped); -1 is ignored.
void unregisterChildProcess(int handle);

}  // namespace gamecam::render
