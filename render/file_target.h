// Writing a whole file to a path the user may have chosen (docs/usage.md "Output files").
//
// The rule, by what the path names once symbolic links are followed (up to 40 of them):
//   - nothing, or a regular file: the bytes go to a temporary sibling "<target>.tmp-<pid>-<n>"
//     (created exclusively, never through a link), are optionally fsync'ed, and the temporary
//     file is renamed onto the target (then the folder is fsync'ed), so a reader sees the old
//     file or the new one and a failed write leaves the old file as it was. A symbolic link
//     stays a link: the file it points to is replaced.
//   - a character device or a FIFO (/dev/null, /dev/stdout, a named pipe): the bytes are
//     written into it directly, as a shell redirection would; nothing is renamed, so the node
//     stays what it was. A FIFO nobody reads is an error (no wait), and so is every write
//     error (ENOSPC from /dev/full).
//   - a folder, a block device, a socket: refused; rockfrac never writes onto a disk device.
// Rename never replaces anything but a regular file.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace rockfrac {

// A file could not be written: the message names the path and the reason.
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class FileTargetKind {
  absent,   // nothing there yet: created (atomically)
  regular,  // replaced atomically
  stream,   // character device or FIFO: written into directly
};

struct FileTarget {
  std::filesystem::path path;  // after following every symbolic link
  FileTargetKind kind = FileTargetKind::absent;
};

// What `path` names, by the rule above. Throws FileWriteError for a folder, a block device,
// a socket, a loop of links, or a path that cannot be examined.
FileTarget resolve_file_target(const std::filesystem::path& path);

enum class Durability {
  flushed,  // the bytes are handed to the kernel (PNG frames: a crash may lose the newest)
  synced,   // fsync of the file before the rename and of the folder after it
};

// Writes all of `bytes` to path by the rule above. Throws FileWriteError naming the path;
// a regular file that was there is then unchanged, and no temporary file is left behind.
void write_file_safely(const std::filesystem::path& path, std::string_view bytes,
                       Durability durability);

// Writes all of `bytes` to fd, going on after short writes and EINTR; false (errno set, ENOSPC
// for a write that made no progress) when the kernel refuses part of it.
bool write_all(int fd, std::string_view bytes);

}  // namespace rockfrac
