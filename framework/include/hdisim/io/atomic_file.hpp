// Whole-file replacement that a crash cannot half-do: the new content is written to a
// temporary file in the target's folder, flushed to disk (fsync), and renamed over
// the target (rename(2) is atomic within a file system), then the folder is synced.
// A reader, or a run killed at any instant (kill -9, power loss after the sync),
// sees either the old file or the complete new one, never a mix.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace hdisim::io {

// One replacement in progress: write the new content to temporary(), then commit().
// Destroyed without commit() (an error, an exception), it deletes the temporary and
// leaves the target untouched. Creates the target's folder.
class AtomicReplacement {
 public:
  explicit AtomicReplacement(std::filesystem::path target);
  ~AtomicReplacement();
  AtomicReplacement(const AtomicReplacement&) = delete;
  AtomicReplacement& operator=(const AtomicReplacement&) = delete;

  const std::filesystem::path& temporary() const { return tmp_; }
  const std::filesystem::path& target() const { return target_; }
  // The temporary must be closed. Throws std::runtime_error naming the file when
  // syncing or renaming fails (the target is then untouched).
  void commit();

 private:
  std::filesystem::path target_, tmp_;
  bool done_ = false;
};

// Calls `write(temporary)` to produce the content, then replaces `target` with it;
// when `write` throws, `target` is untouched and the exception propagates.
void replace_file_atomically(const std::filesystem::path& target,
                             const std::function<void(const std::filesystem::path& temporary)>& write);

// Removes the temporaries of replacements of `target` that processes no longer
// running left behind (killed while writing); returns how many.
std::size_t remove_stale_temporaries(const std::filesystem::path& target);

// The same for a text: the file holds exactly `text` afterwards.
void write_text_atomically(const std::filesystem::path& target, std::string_view text);

}  // namespace hdisim::io
