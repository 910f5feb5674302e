#include "render/file_target.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

namespace rockfrac {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxSymlinkHops = 40;  // as Linux's own limit (ELOOP)

std::string reason(int error) { return std::strerror(error); }

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw FileWriteError("cannot write " + path.string() + ": " + why);
}

// "<target>.tmp-<pid>-<n>": n counts the writes of this process, so concurrent writers of
// one path (the frame writer's threads) never share a temporary file.
fs::path unique_temporary(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  return fs::path(target.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter.fetch_add(1)));
}

void sync_folder(const fs::path& target) {
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // the rename is done; only its durability across a power cut is at stake
  ::fsync(fd);
  ::close(fd);
}

void replace_regular_file(const fs::path& target, std::string_view bytes, Durability durability) {
  const fs::path temporary = unique_temporary(target);
  const int fd =
      ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) fail(target, "cannot create " + temporary.string() + ": " + reason(errno));
  bool written = write_all(fd, bytes);
  if (written && durability == Durability::synced) written = ::fsync(fd) == 0;
  const int write_error = errno;
  const bool closed = ::close(fd) == 0;  // NFS and quotas report lost writes here
  const int close_error = errno;
  if (!written || !closed) {
    ::unlink(temporary.c_str());
    fail(target, reason(written ? close_error : write_error) +
                     " (the previous file, if any, is "
                     "unchanged)");
  }
  if (::rename(temporary.c_str(), target.c_str()) != 0) {
    const int rename_error = errno;
    ::unlink(temporary.c_str());
    fail(target, "cannot rename " + temporary.string() + " onto it: " + reason(rename_error));
  }
  if (durability == Durability::synced) sync_folder(target);
}

void write_into_stream(const fs::path& target, std::string_view bytes) {
  // O_NONBLOCK: opening a FIFO that no process reads fails (ENXIO) instead of waiting forever
  const int fd = ::open(target.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0)
    fail(target, errno == ENXIO ? std::string("no process is reading this FIFO") : reason(errno));
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);  // then block like any write
  const bool written = write_all(fd, bytes);
  const int write_error = errno;
  const bool closed = ::close(fd) == 0;
  const int close_error = errno;
  if (!written || !closed) fail(target, reason(written ? close_error : write_error));
}

}  // namespace

bool write_all(int fd, std::string_view bytes) {
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = ENOSPC;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

FileTarget resolve_file_target(const fs::path& path) {
  fs::path current = path;
  for (int hop = 0; hop <= kMaxSymlinkHops; ++hop) {
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0) {
      if (errno == ENOENT) return {current, FileTargetKind::absent};
      fail(path, reason(errno));
    }
    if (S_ISREG(st.st_mode)) return {current, FileTargetKind::regular};
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return {current, FileTargetKind::stream};
    if (S_ISDIR(st.st_mode)) fail(path, "it is a folder");
    if (S_ISBLK(st.st_mode)) fail(path, "it is a block device (rockfrac never writes onto disks)");
    if (!S_ISLNK(st.st_mode)) fail(path, "it is a socket or another special file");
    std::error_code ec;
    const fs::path link = fs::read_symlink(current, ec);
    if (ec) fail(path, "cannot read the symbolic link " + current.string() + ": " + ec.message());
    current = link.is_absolute() ? link : current.parent_path() / link;
  }
  fail(path, "more than " + std::to_string(kMaxSymlinkHops) + " symbolic links");
}

void write_file_safely(const fs::path& path, std::string_view bytes, Durability durability) {
  const FileTarget target = resolve_file_target(path);
  if (target.kind == FileTargetKind::stream) {
    write_into_stream(target.path, bytes);
  } else {
    replace_regular_file(target.path, bytes, durability);
  }
}

}  // namespace rockfrac
