#include "children.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace quad::launch {

std::vector<int> allowed_cpus() {
  std::vector<int> cpus;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int i = 0; i < CPU_SETSIZE; ++i)
    if (CPU_ISSET(i, &set)) cpus.push_back(i);
  return cpus;
}

void start(Child& c) {
  // A restarted child appends to its log (what it said before it died stays).
  const bool again = c.restarts + c.startup_restarts > 0;  // a restart appends to its log
  const int fd =
      ::open(c.log.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (again ? O_APPEND : O_TRUNC), 0644);
  if (fd < 0) throw std::runtime_error(c.name + ": cannot write log " + c.log.string());
  const pid_t parent = ::getpid();
  std::vector<char*> args;
  for (auto& a : c.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  cpu_set_t cpus;
  CPU_ZERO(&cpus);
  if (c.cpu >= 0) CPU_SET(c.cpu, &cpus);
  const std::string pin_failed =
      "cannot pin to CPU " + std::to_string(c.cpu) + ": running unpinned\n";
  int in[2] = {-1, -1};
  if (c.stdin_pipe && ::pipe2(in, O_CLOEXEC) != 0) {
    ::close(fd);
    throw std::runtime_error(c.name + ": pipe failed: " + std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd);
    throw std::runtime_error(c.name + ": fork failed: " + std::strerror(errno));
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    if (c.fd3 >= 0) ::dup2(c.fd3, 3);  // before the log takes fd 1 and 2
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    if (in[0] >= 0) ::dup2(in[0], STDIN_FILENO);
    // No allocation between fork and exec (the launcher has threads): all prepared above.
    if (c.cpu >= 0 && ::sched_setaffinity(0, sizeof cpus, &cpus) != 0)
      (void)!::write(STDERR_FILENO, pin_failed.data(), pin_failed.size());
    ::execvp(args[0], args.data());
    const std::string msg = "cannot execute " + c.argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!::write(STDERR_FILENO, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(fd);
  if (in[0] >= 0) {
    ::close(in[0]);
    if (c.stdin_fd >= 0) ::close(c.stdin_fd);
    c.stdin_fd = in[1];
  }
  c.pid = pid;
  c.started = true;
}

std::vector<Child*> reap(std::vector<Child>& children) {
  std::vector<Child*> now;
  for (auto& c : children) {
    if (!c.started || c.exited) continue;
    int status = 0;
    rusage ru{};
    if (::wait4(c.pid, &status, WNOHANG, &ru) == c.pid) {
      c.exited = true;
      c.status = status;
      c.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
      c.max_rss_kb = ru.ru_maxrss;
      now.push_back(&c);
    }
  }
  return now;
}

std::string last_error(const std::filesystem::path& log) {
  std::ifstream in(log, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = size > 65536 ? size - 65536 : 0;  // the end of a long log
  in.seekg(from);
  std::string line, last;
  const std::string tag = "] [error] ";
  while (std::getline(in, line))
    if (const auto at = line.find(tag); at != std::string::npos)
      last = line.substr(at + tag.size());
  return last;
}

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "ended (status " + std::to_string(status) + ")";
}

bool exited_ok(const Child& c) {
  if (!c.exited || !WIFEXITED(c.status)) return false;
  const int code = WEXITSTATUS(c.status);
  // Another host's launcher that flew its share whole reports its verdict (verdict.h).
  return code == 0 || (c.role == Role::Launcher && (code == 4 || code == 5));
}

void send_term(Child& c) {
  if (!c.started || c.exited || c.term_sent) return;
  ::kill(c.pid, SIGTERM);
  c.term_sent = true;
  c.term_time = std::chrono::steady_clock::now();
}

void stop_all(std::vector<Child>& children, std::chrono::milliseconds grace) {
  for (auto& c : children) send_term(c);
  const auto until = std::chrono::steady_clock::now() + grace;
  while (std::chrono::steady_clock::now() < until) {
    reap(children);
    bool running = false;
    for (const auto& c : children) running |= c.started && !c.exited;
    if (!running) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& c : children)
    if (c.started && !c.exited) ::kill(c.pid, SIGKILL);
  for (auto& c : children)
    if (c.started && !c.exited) {
      ::waitpid(c.pid, &c.status, 0);
      c.exited = true;
    }
}

}  // namespace quad::launch
