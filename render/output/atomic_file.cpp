// Atomic file writing through a temporary sibling file and rename(2).
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include <gamecam/render/atomic_file.h>
#include <gamecam/render/interrupt.h>

namespace gamecam::render {
namespace {

std::atomic<unsigned> gTempCounter{0};

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string fileNameOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string extensionOf(const std::string& fileName) {
  const auto dot = fileName.find_last_of('.');
  if (dot == std::string::npos || dot == 0) return "";
  return fileName.substr(dot);
}

std::string tempPathFor(const std::string& path, unsigned counter, bool keepExtension) {
  const std::string folder = folderOf(path);
  const std::string name = fileNameOf(path);
  std::string temp = (path.find('/') == std::string::npos ? std::string() : folder + "/") + "." +
                     name + "." + std::to_string(::getpid()) + "." + std::to_string(counter) +
                     ".tmp";
  if (keepExtension) temp += extensionOf(name);
  return temp;
}

[[noreturn]] void throwCreateError(const std::string& path, int err) {
  const std::string folder = folderOf(path);
  std::string hint;
  if (err == ENOENT) hint = "; the folder does not exist, create it first";
  if (err == EACCES || err == EROFS || err == EPERM) hint = "; the folder is not writable";
  throw std::runtime_error("cannot write '" + path + "': cannot create a file in folder '" +
                           folder + "' (" + std::strerror(err) + ")" + hint);
}

}  // namespace

std::string temporarySiblingPath(const std::string& path) {
  return tempPathFor(path, gTempCounter.fetch_add(1), /*keepExtension=*/true);
}

void writeFileAtomically(const std::string& path, const void* data, std::size_t size) {
  if (path.empty()) throw std::invalid_argument("writeFileAtomically: empty path");
  if (!path.empty() && path.back() == '/') {
    throw std::runtime_error("cannot write '" + path + "': the path names a folder, not a file");
  }
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = tempPathFor(path, gTempCounter.fetch_add(1), /*keepExtension=*/false);
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) throwCreateError(path, errno);
  }
  if (fd < 0) throwCreateError(path, EEXIST);
  const int registered = registerTemporaryFile(temp);  // a second SIGINT/SIGTERM removes it

  auto fail = [&](const char* step, int err) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    unregisterTemporaryFile(registered);
    throw std::runtime_error("cannot write '" + path + "': " + step + " failed (" +
                             std::strerror(err) + ")");
  };

  const auto* bytes = static_cast<const unsigned char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, bytes + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("writing", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    fd = -1;
    fail("closing", errno);
  }
  fd = -1;
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    unregisterTemporaryFile(registered);
    throw std::runtime_error("cannot write '" + path + "': renaming the temporary file '" + temp +
                             "' over it failed (" + std::strerror(err) + ")" +
                             (err == EISDIR ? "; a folder of that name exists" : ""));
  }
  unregisterTemporaryFile(registered);
}

void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  writeFileAtomically(path, bytes.data(), bytes.size());
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text.data(), text.size());
}

std::vector<std::uint8_t> readWholeFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw std::runtime_error("cannot read '" + path + "' (" + std::strerror(err) + ")" +
                             (err == ENOENT ? "; check the path" : ""));
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw std::runtime_error("cannot read '" + path + "': it is a folder, not a file");
  }
  std::vector<std::uint8_t> bytes;
  if (st.st_size > 0) bytes.reserve(static_cast<std::size_t>(st.st_size));
  unsigned char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw std::runtime_error("cannot read '" + path + "' (" + std::strerror(err) + ")");
    }
    if (n == 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  ::close(fd);
  return bytes;
}

}  // namespace gamecam::render
