// Child processes (a study's Snakemake and collecting script, the plot script):
// spawned without a shell, so paths need no quoting, and polled so the parent can
// report progress. The one way hdisim starts another program.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hdisim::io {

class Child {
 public:
  // argv[0] is looked up on PATH (a name with a '/' is taken as it is). With `log`, stdout and stderr go to that file
  // (truncated); otherwise they are this process's. `own_group`: the child leads a
  // new process group, so a terminal's Ctrl-C reaches only the parent, which decides
  // how to pass it on. Throws std::runtime_error when argv[0] cannot be started.
  // `stdin_pipe`: the child's stdin is a pipe that release() writes to and closes.
  explicit Child(const std::vector<std::string>& argv, const std::filesystem::path& log = {}, bool own_group = false,
                 bool stdin_pipe = false);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  // Writes `text` to the child's stdin pipe and closes it (EOF after it).
  void release(const std::string& text);
  // The exit code once the child has ended (128 + N after signal N), else nullopt.
  std::optional<int> poll();
  int wait();
  void signal(int sig) const;

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;  // write end of the child's stdin pipe
  std::optional<int> status_;
};

// The full path of `program` on PATH, or empty.
std::filesystem::path find_on_path(const std::string& program);

}  // namespace hdisim::io
