// Atomic file writing: data goes to a temporary file in the target's folder, which is then
// renamed over the target, so readers see either the old file or the complete new one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gamecam::render {

/// Writes `size` bytes to `path` atomically.
///
/// The bytes go to a temporary file `.<name>.<pid>.<random>.tmp` in the same folder, created
/// with the usual permissions (0666 minus the umask); on success it is renamed over `path`.
/// On any error the temporary file is removed, an existing `path` is left untouched and a
/// `std::runtime_error` is thrown whose message names `path`, the failing step and the system
/// error (e.g. "cannot create a file in folder 'out/x' (No such file or directory)").
/// There is no fsync: the rename is atomic against crashes of this process and against
/// concurrent readers, not against a power cut.
void writeFileAtomically(const std::string& path, const void* data, std::size_t size);

/// Convenience overloads of writeFileAtomically().
void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);
void writeFileAtomically(const std::string& path, const std::string& text);

/// A temporary sibling name for `path` that keeps its extension, e.g. "out/a.mp4" ->
/// "out/.a.mp4.<pid>.<counter>.tmp.mp4" (tools such as ffmpeg pick the format from the
/// extension). Unique within this process; the file is not created.
std::string temporarySiblingPath(const std::string& path);

/// Reads a whole file. Throws std::runtime_error naming the path when it cannot be opened
/// or read.
std::vector<std::uint8_t> readWholeFile(const std::string& path);

}  // namespace gamecam::render
