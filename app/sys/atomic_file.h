// Output files that are never seen half-written (docs/usage.md "Faults").
//
// Whole files go to a temporary name in the same folder, are flushed to disk and renamed
// over the target (a regular file only: render/file_target.h), so a reader (or a run killed at any moment) sees the old file or the new
// one. curves.csv grows by appends of whole frames; an append that cannot be completed (a
// full disk) is cut back to the last complete row. Every error names the path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rockfrac::app {

// A file could not be written: the message names the path and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The temporary sibling `path` is written through: "<path>.tmp-<pid>". Files of that form
// are what a killed run may leave behind (remove_temporary_files cleans them up).
std::filesystem::path temporary_path(const std::filesystem::path& path);
bool is_temporary_file(const std::filesystem::path& path);

// Writes `bytes` to path atomically (temporary file, fsync, rename, fsync of the folder) by
// the rule of render/file_target.h: a regular file (or nothing) is replaced whole, a
// character device or FIFO is written into, a folder or block device is refused; rename
// never replaces anything but a regular file. Throws OutputError naming the path (write
// errors such as a full disk included); the previous file is then unchanged.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);
// Streams into the temporary file, then renames it; throws OutputError when the stream
// fails at any point (and removes the temporary file).
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

// Creates `dir` (and its parents) and checks that a file can be created in it. Throws
// OutputError naming the folder.
void prepare_output_folder(const std::filesystem::path& dir);

// Removes the temporary files a killed writer left in `dir` (not recursive). Returns how many.
int remove_temporary_files(const std::filesystem::path& dir);

// A text file that grows by whole records: the file is created atomically with its header,
// and append() writes a record completely or not at all (a failed write is truncated back).
class AppendFile {
 public:
  AppendFile() = default;
  // Replaces any file at path by `initial` (atomically) and opens it for appending.
  void create(const std::filesystem::path& path, std::string_view initial);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  // Appends the bytes and flushes them to disk. Throws OutputError; the file then ends
  // where it ended before the call.
  void append(std::string_view bytes);
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::int64_t size_ = 0;
};

}  // namespace rockfrac::app
