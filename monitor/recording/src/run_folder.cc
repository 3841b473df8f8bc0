#include "quad/monitor/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <random>
#include <thread>

#include "quad/cli/config_error.h"

namespace fs = std::filesystem;

namespace quad {
namespace {

constexpr const char* kLock = ".quad.lock";

std::string read_all(int fd) {
  std::string text;
  char buf[256];
  ssize_t n;
  off_t at = 0;
  while ((n = ::pread(fd, buf, sizeof buf, at)) > 0) {
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

RunFolder::RunFolder(const fs::path& dir, const std::string& run_id, bool force) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError(dir.string() + ": cannot create the output folder: " + ec.message());
  const fs::path lock = dir / kLock;
  std::error_code exists_ec;
  const bool ours = fs::is_regular_file(fs::symlink_status(lock, exists_ec));  // an earlier run
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw ConfigError(lock.string() + ": " +
                      (errno == ELOOP ? std::string("a symbolic link (refused)")
                                      : std::string(std::strerror(errno))));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    // Another launcher is in: of this run (a deployment's host) or of another.
    std::string other;
    for (int i = 0; i < 40 && (other = read_all(fd_)).empty(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (other == run_id) {
      joined_ = true;
      return;
    }
    ::close(fd_);
    fd_ = -1;
    throw ConfigError("output folder " + dir.string() + " is in use by run '" + other +
                      "' (a launcher of it still runs): wait for it to end, or give another "
                      "--out");
  }
  // The first launcher of this run: the folder must hold nothing of an earlier run.
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLock) entries.push_back(e.path());
  if (!entries.empty() && force && !ours) {
    ::close(fd_);
    fd_ = -1;
    fs::remove(lock, ec);  // made just now: the folder is left as it was
    throw ConfigError("output folder " + dir.string() + " holds " + std::to_string(entries.size()) +
                      " entries (e.g. " + entries.front().filename().string() +
                      ") but no earlier run (no " + kLock +
                      "): --force replaces only a run's folder; give another --out");
  }
  if (!entries.empty() && !force) {
    ::close(fd_);
    fd_ = -1;
    throw ConfigError("output folder " + dir.string() + " is not empty (" +
                      std::to_string(entries.size()) + " entries, e.g. " +
                      entries.front().filename().string() +
                      "): give --force to clear it first, or another --out");
  }
  for (const auto& e : entries) {
    fs::remove_all(e, ec);  // a symlink is removed, not followed
    if (ec) throw ConfigError("--force: cannot clear " + e.string() + ": " + ec.message());
    ++cleared_;
  }
  const std::string text = run_id + "\n";
  if (::ftruncate(fd_, 0) != 0 ||
      ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw ConfigError(lock.string() + ": cannot write the run id: " + std::strerror(errno));
}

RunFolder::~RunFolder() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock; the file stays (a run that is over)
}

std::string fresh_run_id() {
  std::random_device rd;
  std::uniform_int_distribution<int> hex(0, 15);
  std::string id;
  for (int i = 0; i < 12; ++i) id.push_back("0123456789abcdef"[hex(rd)]);
  return id;
}

std::string derived_run_id(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char buf[16];
  std::snprintf(buf, sizeof buf, "d%012llx",
                static_cast<unsigned long long>(h & 0xffffffffffffULL));
  return buf;
}

}  // namespace quad
