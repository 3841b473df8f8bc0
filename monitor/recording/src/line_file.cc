#include "quad/monitor/line_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace quad {
namespace {

long long steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

int write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : ENOSPC;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

LineFile::LineFile(const std::filesystem::path& path, const std::string& first_line) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    throw RecordingWriteError("cannot write " + path.string() + ": " +
                              (err == ELOOP
                                   ? std::string("it is a symbolic link (refused: not followed)")
                                   : std::string(std::strerror(err))));
  }
  buffer_ = first_line;
  try {
    write_out();
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

LineFile::~LineFile() {
  if (fd_ >= 0) {
    try {
      write_out();
    } catch (const std::exception&) {
      // Already reported by the writer's owner, or the process is ending on an error.
    }
    ::close(fd_);
  }
}

void LineFile::append(const std::string& lines) {
  if (buffer_.empty()) oldest_ns_ = steady_now_ns();
  buffer_ += lines;
  if (buffer_.size() >= kFlushBytes)
    write_out();
  else
    flush_if_due();
}

void LineFile::flush_if_due() {
  if (!buffer_.empty() &&
      steady_now_ns() - oldest_ns_ >= static_cast<long long>(kFlushSeconds * 1e9))
    write_out();
}

void LineFile::flush() { write_out(); }

void LineFile::write_out() {
  if (fd_ < 0 || buffer_.empty()) return;
  if (const int err = write_all(fd_, buffer_)) {
    // Back to the last whole line: a reader never sees half of one. (Should this fail too,
    // the write's error is still the one to report.)
    const bool trimmed = ::ftruncate(fd_, written_) == 0;
    ::lseek(fd_, written_, SEEK_SET);
    buffer_.clear();
    throw RecordingWriteError(
        "error writing " + path_.string() + ": " + std::strerror(err) +
        (trimmed ? " (kept its first " + std::to_string(written_) + " bytes, whole lines)"
                 : std::string(" (could not cut it back)")));
  }
  written_ += static_cast<long long>(buffer_.size());
  buffer_.clear();
}

void LineFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    write_out();
  } catch (...) {
    fd_ = -1;
    ::close(fd);
    throw;
  }
  fd_ = -1;
  const bool sync_failed = ::fsync(fd) != 0 && errno != EINVAL;
  const int sync_errno = errno;
  if (::close(fd) != 0 || sync_failed)
    throw RecordingWriteError("error writing " + path_.string() + ": " +
                              std::strerror(sync_failed ? sync_errno : errno));
}

}  // namespace quad
