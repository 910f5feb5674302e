#include "app/sys/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "render/file_target.h"

namespace rockfrac::app {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::strerror(error); }

}  // namespace

fs::path temporary_path(const fs::path& path) {
  return fs::path(path.string() + ".tmp-" + std::to_string(::getpid()));
}

bool is_temporary_file(const fs::path& path) {
  return path.filename().string().find(".tmp-") != std::string::npos;
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  try {
    write_file_safely(path, bytes, Durability::synced);
  } catch (const FileWriteError& e) {
    throw OutputError(e.what());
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
