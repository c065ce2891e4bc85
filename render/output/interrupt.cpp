// Interrupts: the signal flag and the async-signal-safe cleanup registry a second signal uses.
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

#include <gamecam/render/interrupt.h>

namespace gamecam::render {
namespace {

constexpr int kFileSlots = 64;
constexpr std::size_t kPathBytes = 4096;
constexpr int kChildSlots = 16;

// A registered temporary: state 0 free, 1 being filled, 2 registered (path valid).
struct FileSlot {
  std::atomic<int> state{0};
  char path[kPathBytes];
};

FileSlot gFiles[kFileSlots];
std::atomic<pid_t> gChildren[kChildSlots];
std::atomic<int> gSignal{0};
std::atomic<bool> gInstalled{false};
struct sigaction gOldInt, gOldTerm;

static_assert(std::atomic<int>::is_always_lock_free && std::atomic<pid_t>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

void say(const char* text) {
  const ssize_t ignored = ::write(2, text, std::strlen(text));
  (void)ignored;
}

// Only async-signal-safe calls: write, kill, waitpid, unlink, _exit.
void onSignal(int sig) {
  const char* name = sig == SIGINT ? "SIGINT" : "SIGTERM";
  int none = 0;
  if (gSignal.compare_exchange_strong(none, sig)) {
    say("\ngamecam: ");
    say(name);
    say(": stopping after this frame, finishing what was written (again to stop at once)\n");
    return;
  }
  for (auto& child : gChildren) {
    const pid_t pid = child.exchange(0);
    if (pid <= 0) continue;
    ::kill(pid, SIGKILL);
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  for (FileSlot& f : gFiles) {
    if (f.state.load(std::memory_order_acquire) == 2) ::unlink(f.path);
  }
  say("gamecam: ");
  say(name);
  say(" again: stopped at once; temporary files removed, the results of this run are "
      "incomplete\n");
  ::_exit(128 + sig);
}

}  // namespace

InterruptHandling::InterruptHandling() {
  if (gInstalled.exchange(true)) {
    throw std::logic_error("InterruptHandling: already installed in this process");
  }
  gSignal.store(0);
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, &gOldInt);
  ::sigaction(SIGTERM, &action, &gOldTerm);
}

InterruptHandling::~InterruptHandling() {
  ::sigaction(SIGINT, &gOldInt, nullptr);
  ::sigaction(SIGTERM, &gOldTerm, nullptr);
  gInstalled.store(false);
}

int interruptSignal() { return gSignal.load(); }

std::string signalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

int registerTemporaryFile(const std::string& path) {
  if (path.size() >= kPathBytes) return -1;
  for (int i = 0; i < kFileSlots; ++i) {
    int expected = 0;
    if (!gFiles[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(gFiles[i].path, path.c_str(), path.size() + 1);
    gFiles[i].state.store(2, std::memory_order_release);
    return i;
  }
  return -1;
}

void unregisterTemporaryFile(int handle) {
  if (handle >= 0 && handle < kFileSlots) gFiles[handle].state.store(0);
}

int registerChildProcess(pid_t pid) {
  for (int i = 0; i < kChildSlots; ++i) {
    pid_t expected = 0;
    if (gChildren[i].compare_exchange_strong(expected, pid)) return i;
  }
  return -1;
}

void unregisterChildProcess(int handle) {
  if (handle >= 0 && handle < kChildSlots) gChildren[handle].store(0);
}

}  // namespace gamecam::render
