#include "hdisim/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace hdisim::io {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what, const fs::path& file, int err) {
  throw std::runtime_error(what + " " + file.string() + ": " + std::strerror(err));
}

void sync_path(const fs::path& p, bool folder) {
  const int fd = ::open(p.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) fail("cannot open for syncing", p, errno);
  const int rc = ::fsync(fd), err = errno;
  ::close(fd);
  // Some file systems refuse fsync on a folder (EINVAL); the rename is still atomic.
  if (rc != 0 && !(folder && err == EINVAL)) fail("cannot sync", p, err);
}

fs::path folder_of(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }

// ".NAME.tmp.": a temporary of NAME is this, the writer's process id, '.', a counter.
std::string temporary_prefix(const fs::path& target) { return "." + target.filename().string() + ".tmp."; }

}  // namespace

std::size_t remove_stale_temporaries(const fs::path& target) {
  const std::string prefix = temporary_prefix(target);
  std::vector<fs::path> stale;
  std::error_code ec;
  for (fs::directory_iterator it(folder_of(target), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string id = name.substr(prefix.size(), name.find('.', prefix.size()) - prefix.size());
    if (id.empty() || id.size() > 9 || id.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = pid_t(std::stol(id));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(it->path());
  }
  std::size_t removed = 0;
  for (const auto& p : stale) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

AtomicReplacement::AtomicReplacement(fs::path target) : target_(std::move(target)) {
  // Unique within the folder: the pid separates processes, the counter threads and calls.
  static std::atomic<unsigned> counter{0};
  const fs::path folder = folder_of(target_);
  fs::create_directories(folder);
  tmp_ = folder / (temporary_prefix(target_) + std::to_string(::getpid()) + "." + std::to_string(counter++));
}

AtomicReplacement::~AtomicReplacement() {
  if (done_) return;
  std::error_code ignored;
  fs::remove(tmp_, ignored);
}

void AtomicReplacement::commit() {
  if (done_) throw std::logic_error("AtomicReplacement::commit() twice for " + target_.string());
  sync_path(tmp_, false);
  if (std::rename(tmp_.c_str(), target_.c_str()) != 0) fail("cannot replace", target_, errno);
  done_ = true;
  sync_path(folder_of(target_), true);
}

void replace_file_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  AtomicReplacement r(target);
  write(r.temporary());
  r.commit();
}

void write_text_atomically(const fs::path& target, std::string_view text) {
  replace_file_atomically(target, [&](const fs::path& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) fail("cannot write", target, errno);
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int err = errno;
    if (std::fclose(f) != 0 || !ok) fail("error writing", target, ok ? errno : err);
  });
}

}  // namespace hdisim::io
