// A text file that a reader never sees torn: lines are buffered whole and written with write(2)
// when the buffer holds kFlushBytes or the oldest unwritten line is kFlushSeconds old (checked
// on each append and by flush_if_due()), so after a SIGKILL the file ends on a whole line, at
// most that much behind - unless the kill lands inside a write(2), which Linux may cut at a
// page; trim_torn_line() (recording.h; the launcher calls it when its recorder was killed)
// then removes the part line. The file is created without following a symlink (O_NOFOLLOW: a
// planted link is refused, not written through). A failed write (a full disk) throws
// RecordingWriteError at once, naming the path and the reason, and cuts the file back to its
// last whole line so that what was written stays readable. The CSVs of a run are LineFiles.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace quad {

// A recording file could not be written (a full disk, an I/O error, a symlink in the way).
class RecordingWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes all of `data` to the file descriptor `fd` (write(2) again after a short write or an
// EINTR); 0, or the errno of the write that failed (ENOSPC for one that wrote nothing).
int write_all(int fd, const std::string& data);

class LineFile {
 public:
  static constexpr std::size_t kFlushBytes = 64 * 1024;
  static constexpr double kFlushSeconds = 0.5;

  // Creates (truncates) `path` and writes `first_line` (e.g. a CSV header, '\n' included).
  // Throws RecordingWriteError naming the path when it cannot.
  LineFile(const std::filesystem::path& path, const std::string& first_line);
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  // Appends whole lines (`lines` ends in '\n').
  void append(const std::string& lines);
  // Writes the buffered lines if the oldest is kFlushSeconds old.
  void flush_if_due();
  // Writes what is buffered.
  void flush();
  // Flushes, syncs and closes; throws on a write error (disk full, ...).
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  void write_out();
  std::filesystem::path path_;
  int fd_ = -1;
  long long written_ = 0;     // bytes in the file, all whole lines
  std::string buffer_;        // whole lines not yet written
  long long oldest_ns_ = -1;  // steady time of the oldest buffered line
};

}  // namespace quad
