// VideoWriter: spawns ffmpeg with posix_spawnp (no shell) and pipes raw frames (I420 converted
// here, or RGBA) to it from a writer thread.
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <dirent.h>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <mutex>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/uio.h>
#include <sys/wait.h>
#include <thread>
#include <time.h>
#include <unistd.h>
#include <vector>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/interrupt.h>
#include <gamecam/render/video_writer.h>

#include "yuv420.h"

extern char** environ;

namespace gamecam::render {
namespace {

std::string lowerExtension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext;
}

std::string formatRate(double fps) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", fps);
  return buffer;
}

std::string quoteForLog(const std::string& arg) {
  if (arg.find_first_of(" \t'\"\\$") == std::string::npos && !arg.empty()) return arg;
  std::string quoted = "'";
  for (char c : arg) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Sends all bytes to a pipe with SIGPIPE blocked for this thread, so a dead reader gives
// EPIPE instead of killing the process; a SIGPIPE raised by our write is consumed.
// With `splice` the pages go into the pipe by vmsplice() (ffmpeg's read copies them out of
// our buffer) instead of being copied into the pipe by write(): measured at 720p, 0.57 ->
// 0.29 ms of CPU per I420 frame for both sides together. The caller must then leave the bytes
// untouched until ffmpeg has read them. `splice` is cleared (and write() used) where the
// kernel refuses vmsplice; `spliced` is set when any byte went by vmsplice.
// Returns 0 or the errno of the failed write.
int sendAllNoSigpipe(int fd, const std::uint8_t* data, std::size_t size, bool& splice,
                     bool& spliced) {
  sigset_t pipeSet, oldSet;
  sigemptyset(&pipeSet);
  sigaddset(&pipeSet, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSet, &oldSet);
  sigset_t pending;
  sigpending(&pending);
  const bool wasPending = sigismember(&pending, SIGPIPE) == 1;

  int result = 0;
  std::size_t done = 0;
  while (done < size) {
    ssize_t n;
    if (splice) {
      iovec chunk{const_cast<std::uint8_t*>(data + done), size - done};
      n = ::vmsplice(fd, &chunk, 1, 0);
      if (n < 0 && (errno == EINVAL || errno == ENOSYS || errno == EPERM)) {
        splice = false;
        continue;
      }
      if (n > 0) spliced = true;
    } else {
      n = ::write(fd, data + done, size - done);
    }
    if (n < 0) {
      if (errno == EINTR) continue;
      result = errno;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (result == EPIPE && !wasPending) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipeSet, nullptr, &zero) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &oldSet, nullptr);
  return result;
}

// ffmpeg's environment: ours, with glibc's malloc told to serve buffers below 32 MiB from the
// heap and to keep up to 256 MiB of freed heap. By default every frame-sized buffer ffmpeg
// allocates on its main thread is a fresh mmap, or heap given back and faulted in again:
// ~340 page faults a frame. Measured with x264 on one thread at 720p: 7.5 -> 3.4 ms of CPU per
// frame (with more threads the other arenas hide it; the mmap threshold alone makes swscale's
// path 4x slower, hence the trim threshold). A GLIBC_TUNABLES of the user's is kept and comes
// after ours, so its settings win.
std::vector<std::string> childEnvironment() {
  static const char kTunables[] =
      "GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=268435456";
  std::vector<std::string> env;
  bool merged = false;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "GLIBC_TUNABLES=", 15) == 0) {
      env.push_back(std::string(kTunables) + ":" + (*e + 15));
      merged = true;
    } else {
      env.emplace_back(*e);
    }
  }
  if (!merged) env.emplace_back(kTunables);
  return env;
}

std::string readAll(int fd) {
  std::string text;
  if (fd < 0 || ::lseek(fd, 0, SEEK_SET) != 0) return text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

std::string tailOf(std::string text, std::size_t maxChars) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.size() > maxChars) text = "..." + text.substr(text.size() - maxChars);
  return text;
}

/// Whether this process may move a SCHED_IDLE child back to SCHED_OTHER (at nice 0), which
/// the kernel allows with CAP_SYS_NICE or an RLIMIT_NICE of at least 20 (see sched(7)).
bool mayLeaveIdlePolicy() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NICE, &limit) == 0 &&
      (limit.rlim_cur == RLIM_INFINITY || limit.rlim_cur >= 20)) {
    return true;
  }
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("CapEff:", 0) == 0) {
      const unsigned long long caps = std::strtoull(line.c_str() + 7, nullptr, 16);
      return ((caps >> 23) & 1u) != 0;  // CAP_SYS_NICE
    }
  }
  return false;
}

/// `buffer` = the I420 conversion of a width x height RGBA frame.
void convertToI420(const std::uint8_t* rgba, int width, int height,
                   std::vector<std::uint8_t>& buffer) {
  buffer.resize(detail::yuv420LayoutFor(width, height).totalBytes());
  detail::convertRgbaToYuv420(rgba, width, height, buffer.data());
}

/// How long addFrame() waits for a background ffmpeg before it makes it Normal: far longer
/// than any frame takes to encode (~10 ms at 1920x1080) or ffmpeg takes to start (~0.15 s).
constexpr std::chrono::milliseconds kStarvedEncoder{500};

}  // namespace

/// Three frame buffers passed between the caller (fills a spare one) and the writer thread
/// (sends pending ones to the pipe, in order). A buffer sent by vmsplice() stays in use until
/// ffmpeg has read it (with read(), which copies): certainly once a whole pipe's capacity has
/// been sent after it (the pipe holds no more, in order), which the next frame does as the
/// pipe is made no larger than a frame.
/// So at most one buffer waits for that, and the caller can fill one while another is sent.
/// Frames handed over whole (take()) wait in one of two RGBA slots until the thread converts
/// them into a spare buffer; the caller gets the other slot back. Frames go out in the order
/// they came, whichever way they came.
/// After a failed write the thread drops what is left, and the caller's next push() or take()
/// reports the error.
struct VideoWriter::Queue {
  int fd;
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::uint8_t> buffers[3];
  std::vector<int> spare{2, 1, 0};
  // what to send, oldest first: a buffer (>= 0), or an RGBA slot to convert first (-1 - slot)
  std::deque<int> pending;
  // spliced buffers ffmpeg may still read, oldest first, with the stream offset of their end
  std::deque<std::pair<int, std::uint64_t>> inPipe;
  struct Slot {
    std::vector<std::uint8_t> rgba;
    int width = 0, height = 0;
  };
  Slot slots[2];
  std::vector<int> spareSlots{1, 0};
  std::uint64_t streamBytes = 0;  // bytes sent so far
  std::size_t pipeCapacity = 0;   // bytes
  bool splice = false;            // send by vmsplice()
  bool closing = false;
  int error = 0;         // errno of the first failed write
  int failedFrame = -1;  // the frame it happened on
  int sent = 0;          // frames written completely
  std::thread thread;
  /// Called (once, on the caller's thread, unlocked) when push() or take() has waited
  /// kStarvedEncoder for room.
  std::function<void()> onStall;

  /// Sizes the pipe for frames of `frameBytes`: the largest power of two up to 1 MiB (Linux's
  /// limit without privileges) that is no larger than a frame, so that vmsplice() can be used;
  /// frames smaller than a page are written.
  Queue(int pipeFd, std::size_t frameBytes) : fd(pipeFd) {
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    std::size_t size = std::size_t(1) << 20;
    while (size > frameBytes && size > page) size /= 2;
    int got = ::fcntl(fd, F_SETPIPE_SZ, static_cast<int>(size));
    if (got < 0) got = ::fcntl(fd, F_GETPIPE_SZ);  // e.g. over the user's pipe quota
    if (got > 0 && static_cast<std::size_t>(got) <= frameBytes) {
      pipeCapacity = static_cast<std::size_t>(got);
      splice = true;
    }
    thread = std::thread([this] { run(); });
  }
  ~Queue() { close(); }

  /// Converts RGBA slot `slot` (I420) into a spare buffer, which takes its place in the queue.
  /// Called on the thread, locked, with the slot at the front; unlocks while converting.
  void convertFront(std::unique_lock<std::mutex>& lock, int slot) {
    const int b = spare.back();
    spare.pop_back();
    Slot& from = slots[slot];
    std::vector<std::uint8_t>& buffer = buffers[b];
    lock.unlock();
    convertToI420(from.rgba.data(), from.width, from.height, buffer);
    lock.lock();
    pending.front() = b;
    spareSlots.push_back(slot);
    changed.notify_all();
  }

  void run() {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return closing || !pending.empty(); });
      if (pending.empty()) return;  // closing, everything sent
      if (pending.front() < 0) {
        const int slot = -1 - pending.front();
        if (error != 0) {  // dropped
          pending.pop_front();
          spareSlots.push_back(slot);
          changed.notify_all();
          continue;
        }
        convertFront(lock, slot);  // a spare buffer exists: at most one is in the pipe
      }
      const int b = pending.front();
      const bool skip = error != 0;
      bool useSplice = splice, spliced = false;
      lock.unlock();
      const int err =
          skip ? 0 : sendAllNoSigpipe(fd, buffers[b].data(), buffers[b].size(), useSplice, spliced);
      lock.lock();
      splice = useSplice;
      pending.pop_front();
      if (!skip) streamBytes += buffers[b].size();
      if (spliced && err == 0) {
        inPipe.emplace_back(b, streamBytes);
      } else {
        spare.push_back(b);
      }
      while (!inPipe.empty() && (err != 0 || streamBytes - inPipe.front().second >= pipeCapacity)) {
        spare.push_back(inPipe.front().first);
        inPipe.pop_front();
      }
      if (err != 0) {
        error = err;
        failedFrame = sent;
      } else if (!skip) {
        ++sent;
      }
      changed.notify_all();
    }
  }

  /// Waits until `ready` holds, calling onStall once should that take kStarvedEncoder.
  template <typename Ready>
  void waitFor(std::unique_lock<std::mutex>& lock, Ready ready) {
    if (onStall && !changed.wait_for(lock, kStarvedEncoder, ready)) {
      const std::function<void()> stalled = std::move(onStall);
      onStall = nullptr;
      lock.unlock();
      stalled();
      lock.lock();
    }
    changed.wait(lock, ready);
  }

  /// Fills a spare buffer (waiting for one) from `frame`: its I420 conversion, or a copy of
  /// its RGBA bytes; and queues it. The errno of a failed earlier write instead.
  int push(const Image& frame, VideoPipeFormat format) {
    std::unique_lock<std::mutex> lock(mutex);
    // A buffer, and one more for a slot queued before this frame (the thread converts into it).
    auto slotsQueued = [&] { return 2 - static_cast<int>(spareSlots.size()); };
    waitFor(lock, [&] { return static_cast<int>(spare.size()) > slotsQueued() || error != 0; });
    if (error != 0) return error;
    const int b = spare.back();
    spare.pop_back();
    lock.unlock();
    std::vector<std::uint8_t>& buffer = buffers[b];
    if (format == VideoPipeFormat::Yuv420) {
      convertToI420(frame.rgba.data(), frame.width, frame.height, buffer);
    } else {
      buffer.assign(frame.rgba.begin(), frame.rgba.end());
    }
    lock.lock();
    pending.push_back(b);
    changed.notify_all();
    return 0;
  }

  /// Queues `frame`'s pixels for the thread to convert (I420), waiting for a spare slot, and
  /// leaves that slot's old pixels (of no meaning, resized to the frame's size) in `frame`.
  /// The errno of a failed earlier write instead.
  int take(Image& frame) {
    std::unique_lock<std::mutex> lock(mutex);
    waitFor(lock, [&] { return !spareSlots.empty() || error != 0; });
    if (error != 0) return error;
    const int slot = spareSlots.back();
    spareSlots.pop_back();
    Slot& to = slots[slot];
    to.rgba.swap(frame.rgba);
    to.width = frame.width;
    to.height = frame.height;
    pending.push_back(-1 - slot);
    changed.notify_all();
    lock.unlock();
    frame.rgba.resize(to.rgba.size());  // allocates only the first two times
    return 0;
  }

  /// Sends what is queued (or drops it after a failure) and ends the thread.
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      closing = true;
    }
    changed.notify_all();
    if (thread.joinable()) thread.join();
  }
};

VideoWriter::VideoWriter(std::string path, const VideoSettings& settings)
    : path_(std::move(path)), settings_(settings) {
  if (path_.empty()) throw std::invalid_argument("VideoWriter: empty output path");
  if (settings.width <= 0 || settings.height <= 0) {
    throw std::invalid_argument("VideoWriter: bad video size " + std::to_string(settings.width) +
                                "x" + std::to_string(settings.height));
  }
  if (!(settings.framesPerSecond > 0.0) || settings.framesPerSecond > 1000.0) {
    throw std::invalid_argument("VideoWriter: frame rate must be in (0, 1000] Hz, got " +
                                formatRate(settings.framesPerSecond));
  }
  if (settings.qp < -1 || settings.qp > 51) {
    throw std::invalid_argument("VideoWriter: qp must be in 0..51, or -1 for crf, got " +
                                std::to_string(settings.qp));
  }
  if (settings.crf < 0 || settings.crf > 51) {
    throw std::invalid_argument("VideoWriter: crf must be in 0..51, got " +
                                std::to_string(settings.crf));
  }
  if (settings.threads < 0 || settings.threads > 64) {
    throw std::invalid_argument("VideoWriter: threads must be in 0..64 (0: ffmpeg's choice), got " +
                                std::to_string(settings.threads));
  }
  if (settings.ffmpeg.empty()) throw std::invalid_argument("VideoWriter: empty ffmpeg program");
  if (settings.keyframeInterval < 0) {
    throw std::invalid_argument("VideoWriter: keyframeInterval must be >= 0, got " +
                                std::to_string(settings.keyframeInterval));
  }

  // Reserve the temporary name ourselves: this reports an unwritable folder now, with a
  // clear message, instead of through ffmpeg after the first frames.
  tempPath_ = temporarySiblingPath(path_);
  {
    const int fd = ::open(tempPath_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      const int err = errno;
      std::string folder = path_.find('/') == std::string::npos
                               ? std::string(".")
                               : path_.substr(0, std::max<std::size_t>(1, path_.find_last_of('/')));
      throw std::runtime_error(
          "cannot write video '" + path_ + "': cannot create a file in folder '" + folder + "' (" +
          std::strerror(err) + ")" +
          (err == ENOENT ? "; the folder does not exist, create it first" : ""));
    }
    ::close(fd);
  }
  tempSlot_ = registerTemporaryFile(tempPath_);  // a second SIGINT/SIGTERM removes it

  const bool yuv = settings.pipeFormat == VideoPipeFormat::Yuv420;
  const detail::Yuv420Layout layout = detail::yuv420LayoutFor(settings.width, settings.height);
  // I420 arrives already padded to even sizes; RGBA is padded by ffmpeg's pad filter.
  const std::string size =
      yuv ? std::to_string(layout.paddedWidth) + "x" + std::to_string(layout.paddedHeight)
          : std::to_string(settings.width) + "x" + std::to_string(settings.height);
  std::vector<std::string> args = {settings.ffmpeg,
                                   "-hide_banner",
                                   "-nostdin",
                                   "-nostats",
                                   "-loglevel",
                                   "error",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   yuv ? "yuv420p" : "rgba",
                                   "-s",
                                   size,
                                   "-r",
                                   formatRate(settings.framesPerSecond),
                                   "-i",
                                   "-"};
  if (!yuv && (settings.width % 2 != 0 || settings.height % 2 != 0)) {
    args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  }
  args.insert(args.end(), {"-c:v", "libx264", "-preset", settings.preset});
  if (settings.qp >= 0) {
    args.insert(args.end(), {"-qp", std::to_string(settings.qp)});
  } else {
    args.insert(args.end(), {"-crf", std::to_string(settings.crf)});
  }
  if (settings.threads > 0) args.insert(args.end(), {"-threads", std::to_string(settings.threads)});
  if (settings.keyframeInterval > 0) {
    args.insert(args.end(),
                {"-g", std::to_string(settings.keyframeInterval), "-sc_threshold", "0"});
  }
  args.insert(args.end(), {"-pix_fmt", "yuv420p"});
  if (yuv) {  // what convertRgbaToYuv420() produces, from sRGB frames
    args.insert(args.end(), {"-colorspace", "smpte170m", "-color_range", "tv", "-color_primaries",
                             "bt709", "-color_trc", "iec61966-2-1"});
  }
  const std::string ext = lowerExtension(path_);
  if (ext == ".mp4" || ext == ".mov" || ext == ".m4v") {
    args.insert(args.end(), {"-movflags", "+faststart"});
  }
  args.insert(args.end(), {"-y", tempPath_});
  for (const auto& a : args) commandLine_ += (commandLine_.empty() ? "" : " ") + quoteForLog(a);

  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0) {
    const int err = errno;
    removeTemp();
    throw std::runtime_error("cannot write video '" + path_ + "': pipe() failed (" +
                             std::strerror(err) + ")");
  }
  stderrFd_ = ::memfd_create("gamecam-ffmpeg-stderr", MFD_CLOEXEC);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  if (stderrFd_ >= 0) posix_spawn_file_actions_adddup2(&actions, stderrFd_, 2);

  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  // Its own process group: a terminal's Ctrl-C (SIGINT to the foreground group) reaches this
  // process, which then finishes the video, and not ffmpeg, which would end it first.
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);

  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = childEnvironment();
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const int rc =
      posix_spawnp(&pid_, settings.ffmpeg.c_str(), &actions, &attr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(pipeFds[0]);
  if (rc != 0) {
    pid_ = -1;
    ::close(pipeFds[1]);
    if (stderrFd_ >= 0) ::close(stderrFd_);
    stderrFd_ = -1;
    removeTemp();
    const bool onPath = settings.ffmpeg.find('/') == std::string::npos;
    if (rc == ENOENT) {
      throw std::runtime_error(
          "cannot write video '" + path_ + "': " +
          (onPath ? "'" + settings.ffmpeg + "' was not found on PATH"
                  : "'" + settings.ffmpeg + "' does not exist") +
          "; install the Debian package 'ffmpeg' (sudo apt-get install ffmpeg) or give the "
          "path of an ffmpeg program");
    }
    throw std::runtime_error("cannot write video '" + path_ + "': cannot start '" +
                             settings.ffmpeg + "' (" + std::strerror(rc) + ")");
  }
  pipeFd_ = pipeFds[1];
  childSlot_ = registerChildProcess(pid_);  // a second SIGINT/SIGTERM kills and reaps it
  // In the background ffmpeg runs under SCHED_IDLE, only where that can be undone (see
  // EncoderPriority). posix_spawn() takes no SCHED_IDLE, so it is set here: posix_spawnp()
  // returns once the child has exec'd, before ffmpeg has made any thread (threads inherit it).
  background_ = false;
  if (settings.priority == EncoderPriority::Background && mayLeaveIdlePolicy()) {
    sched_param idle{};
    idle.sched_priority = 0;
    background_ = ::sched_setscheduler(pid_, SCHED_IDLE, &idle) == 0;
  }
  queue_ = std::make_unique<Queue>(
      pipeFd_,
      yuv ? layout.totalBytes() : std::size_t(settings.width) * std::size_t(settings.height) * 4);
  if (background_) queue_->onStall = [this] { raiseEncoderPriority(); };
}

void VideoWriter::raiseEncoderPriority() {
  if (!background_ || pid_ <= 0) return;
  background_ = false;
  // Each thread has its own policy: move every one, and look again for threads made
  // meanwhile (they inherit from their creator), until a pass finds none left.
  const std::string tasks = "/proc/" + std::to_string(pid_) + "/task";
  for (int pass = 0; pass < 4; ++pass) {
    DIR* dir = ::opendir(tasks.c_str());
    if (!dir) return;
    bool moved = false;
    while (const dirent* entry = ::readdir(dir)) {
      const pid_t tid = static_cast<pid_t>(std::atoi(entry->d_name));
      if (tid <= 0 || ::sched_getscheduler(tid) != SCHED_IDLE) continue;
      sched_param normal{};
      normal.sched_priority = 0;
      if (::sched_setscheduler(tid, SCHED_OTHER, &normal) == 0) moved = true;
    }
    ::closedir(dir);
    if (!moved) return;
  }
}

VideoWriter::~VideoWriter() {
  if (!finished_) {
    stopChild();
    removeTemp();
  }
  if (stderrFd_ >= 0) ::close(stderrFd_);
}

void VideoWriter::removeTemp() {
  ::unlink(tempPath_.c_str());
  unregisterTemporaryFile(tempSlot_);
  tempSlot_ = -1;
}

void VideoWriter::stopWriter() {
  if (queue_) queue_->close();
}

void VideoWriter::stopChild() {
  if (pid_ > 0) ::kill(pid_, SIGKILL);  // first: a write blocked on the pipe then fails
  stopWriter();
  if (pipeFd_ >= 0) ::close(pipeFd_);
  pipeFd_ = -1;
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    unregisterChildProcess(childSlot_);
    childSlot_ = -1;
  }
}

int VideoWriter::reap() {
  stopWriter();
  if (pipeFd_ >= 0) ::close(pipeFd_);
  pipeFd_ = -1;
  if (pid_ <= 0) return -1;
  int raw = 0;
  pid_t r;
  while ((r = ::waitpid(pid_, &raw, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  unregisterChildProcess(childSlot_);
  childSlot_ = -1;
  return r > 0 ? raw : -1;
}

void VideoWriter::fail(const std::string& what, int rawStatus) {
  failed_ = true;
  finished_ = true;
  removeTemp();
  std::string status = "failed";
  if (rawStatus >= 0 && WIFEXITED(rawStatus)) {
    status = "exited with code " + std::to_string(WEXITSTATUS(rawStatus));
  } else if (rawStatus >= 0 && WIFSIGNALED(rawStatus)) {
    status = std::string("was killed by signal ") + strsignal(WTERMSIG(rawStatus));
  }
  const std::string err = tailOf(readAll(stderrFd_), 2000);
  std::string text = "cannot write video '" + path_ + "': " + what + "ffmpeg " + status;
  if (!err.empty()) text += ":\n" + err;
  if (err.find("libx264") != std::string::npos) {
    text += "\n(this ffmpeg lacks the libx264 encoder; Debian's package 'ffmpeg' has it)";
  }
  throw std::runtime_error(text + "\ncommand: " + commandLine_);
}

void VideoWriter::checkFrame(const Image& frame) const {
  if (finished_) {
    throw std::runtime_error("cannot write video '" + path_ + "': " +
                             (failed_ ? "ffmpeg already failed" : "finish() was already called"));
  }
  if (frame.width != settings_.width || frame.height != settings_.height ||
      frame.rgba.size() != std::size_t(frame.width) * std::size_t(frame.height) * 4) {
    throw std::invalid_argument("video '" + path_ + "': frame " + std::to_string(frames_) + " is " +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                " (" + std::to_string(frame.rgba.size()) + " bytes), expected " +
                                std::to_string(settings_.width) + "x" +
                                std::to_string(settings_.height) + " RGBA8");
  }
}

void VideoWriter::queued(int err) {
  if (err != 0) {
    const int failed = queue_->failedFrame;
    const int status = reap();
    fail("sending frame " + std::to_string(failed) + " failed (" + std::strerror(err) + "); ",
         status);
  }
  ++frames_;
}

void VideoWriter::addFrame(const Image& frame) {
  checkFrame(frame);
  queued(queue_->push(frame, settings_.pipeFormat));
}

void VideoWriter::takeFrame(Image& frame) {
  if (settings_.pipeFormat != VideoPipeFormat::Yuv420) return addFrame(frame);
  checkFrame(frame);
  queued(queue_->take(frame));
}

void VideoWriter::finish() {
  if (finished_) {
    if (failed_) throw std::runtime_error("cannot write video '" + path_ + "': ffmpeg failed");
    return;
  }
  if (frames_ == 0) {
    failed_ = true;
    finished_ = true;
    stopChild();
    removeTemp();
    throw std::runtime_error("cannot write video '" + path_ + "': no frames were added");
  }
  const int raw = reap();
  if (raw < 0 || !WIFEXITED(raw) || WEXITSTATUS(raw) != 0) fail("", raw);
  if (queue_->error != 0) {
    fail("sending frame " + std::to_string(queue_->failedFrame) + " failed (" +
             std::strerror(queue_->error) + "); ",
         raw);
  }
  finished_ = true;
  if (::rename(tempPath_.c_str(), path_.c_str()) == 0) {
    unregisterTemporaryFile(tempSlot_);
    tempSlot_ = -1;
  } else {
    const int e = errno;
    removeTemp();
    failed_ = true;
    throw std::runtime_error("cannot write video '" + path_ + "': renaming '" + tempPath_ +
                             "' failed (" + std::strerror(e) + ")");
  }
}

}  // namespace gamecam::render
