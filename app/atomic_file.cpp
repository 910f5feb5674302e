#include "app/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::strerror(error); }

// Writes all of `bytes` to fd; false (errno set) when the kernel refuses part of it.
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

}  // namespace

fs::path temporary_path(const fs::path& path) {
  return fs::path(path.string() + ".tmp-" + std::to_string(::getpid()));
}

bool is_temporary_file(const fs::path& path) {
  return path.filename().string().find(".tmp-") != std::string::npos;
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  const fs::path temporary = temporary_path(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError("cannot create " + temporary.string() + ": " + reason(errno));
  const bool written = write_all(fd, bytes) && ::fsync(fd) == 0;
  const int write_error = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    ::unlink(temporary.c_str());
    throw OutputError("cannot write " + path.string() + ": " +
                      reason(written ? errno : write_error));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int rename_error = errno;
    ::unlink(temporary.c_str());
    throw OutputError("cannot rename " + temporary.string() + " to " + path.string() + ": " +
                      reason(rename_error));
  }
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream buffer;
  write(buffer);
  if (!buffer) throw OutputError("cannot format " + path.string());
  write_file_atomically(path, buffer.view());
}

void prepare_output_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw OutputError("cannot create the output folder " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir, ec))
    throw OutputError("the output folder " + dir.string() + " is not a folder");
  const fs::path probe = temporary_path(dir / ".rockfrac-write-test");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputError("cannot write into the output folder " + dir.string() + ": " + reason(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

int remove_temporary_files(const fs::path& dir) {
  std::error_code ec;
  int removed = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file(ec) && is_temporary_file(e.path()) && fs::remove(e.path(), ec)) ++removed;
  return removed;
}

void AppendFile::create(const fs::path& path, std::string_view initial) {
  close();
  write_file_atomically(path, initial);
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw OutputError("cannot open " + path.string() + ": " + reason(errno));
  path_ = path;
  size_ = static_cast<std::int64_t>(initial.size());
}

AppendFile::~AppendFile() { close(); }

void AppendFile::append(std::string_view bytes) {
  if (fd_ < 0) throw OutputError("cannot append to " + path_.string() + ": the file is not open");
  if (write_all(fd_, bytes) && ::fdatasync(fd_) == 0) {
    size_ += static_cast<std::int64_t>(bytes.size());
    return;
  }
  const int error = errno;
  // keep only complete records: cut off whatever part of this append reached the file
  const bool restored = ::ftruncate(fd_, size_) == 0;
  throw OutputError("cannot append to " + path_.string() + ": " + reason(error) +
                    (restored ? "" : " (and cutting the partial record failed)"));
}

void AppendFile::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace rockfrac::app
