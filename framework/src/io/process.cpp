#include "hdisim/io/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace hdisim::io {

namespace {
int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}
}  // namespace

std::filesystem::path find_on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return std::filesystem::exists(program) ? program : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

Child::Child(const std::vector<std::string>& argv, const std::filesystem::path& log, bool own_group,
             bool stdin_pipe) {
  const auto exe = find_on_path(argv.at(0));
  if (exe.empty()) throw std::runtime_error("cannot find '" + argv[0] + "' on PATH");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  int pipe_fd[2] = {-1, -1};
  if (stdin_pipe && ::pipe2(pipe_fd, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  if (stdin_pipe) posix_spawn_file_actions_adddup2(&files, pipe_fd[0], 0);  // dup2 clears close-on-exec on fd 0
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
  }
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // The child starts with default signal handling even if the parent is catching some.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  short flags = POSIX_SPAWN_SETSIGDEF;
  if (own_group) {
    flags |= POSIX_SPAWN_SETPGROUP;
    posix_spawnattr_setpgroup(&attr, 0);
  }
  posix_spawnattr_setflags(&attr, flags);
  std::fflush(nullptr);
  const int rc = posix_spawn(&pid_, exe.c_str(), &files, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (stdin_pipe) {
    ::close(pipe_fd[0]);
    if (rc == 0) stdin_fd_ = pipe_fd[1];
    else ::close(pipe_fd[1]);
  }
  if (rc != 0) throw std::runtime_error("cannot start " + exe.string() + ": " + std::strerror(rc));
}

Child::~Child() {
  if (stdin_fd_ >= 0) ::close(stdin_fd_);  // EOF: a child waiting to be released stops
}

void Child::release(const std::string& text) {
  if (stdin_fd_ < 0) return;
  // A child that has already gone makes the write fail with EPIPE, not SIGPIPE.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(stdin_fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += std::size_t(n);
  }
  ::sigaction(SIGPIPE, &old, nullptr);
  ::close(stdin_fd_);
  stdin_fd_ = -1;
}

std::optional<int> Child::poll() {
  if (status_) return status_;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) status_ = exit_code(status);
  else if (r < 0 && errno != EINTR) status_ = -1;
  return status_;
}

int Child::wait() {
  while (!status_) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, 0);
    if (r == pid_) status_ = exit_code(status);
    else if (r < 0 && errno != EINTR) status_ = -1;
  }
  return *status_;
}

void Child::signal(int sig) const {
  if (!status_ && pid_ > 0) ::kill(pid_, sig);
}

}  // namespace hdisim::io
