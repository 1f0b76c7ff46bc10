// Files that appear under their final name only once they are complete.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace rcmsim::run {

/// The one rule for every file rcmsim writes (docs/outputs.md): a path that does not exist, or
/// a regular file, is written atomically; a symbolic link is followed (its target is written,
/// the link stays); a folder, a device, a pipe or a socket is refused. Returns the path to
/// write (a link's final target); throws OutputPathError naming the path and what it is.
std::string resolveOutputFile(const std::string& path);

/// An output path that the rule refuses.
class OutputPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` atomically: to "<path>.tmp" first, flushed, then renamed.
/// Throws std::runtime_error naming the path when any step fails.
void writeFileAtomically(const std::string& path, const std::string& content);

/// A FILE* stream written under "<path>.tmp" and renamed to `path` by commit(). If the object is
/// destroyed without commit(), the temporary file is removed, so a half-written result never
/// appears under its final name. `path` goes through resolveOutputFile() first.
class AtomicFile {
 public:
  /// Opens "<path>.tmp" for writing with a large stdio buffer; throws std::runtime_error on failure.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write to.
  std::FILE* stream() { return f_; }
  /// Flushes, closes and renames to the final name; throws std::runtime_error on failure.
  void commit();
  /// The final path.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string tmp_;
  std::FILE* f_{nullptr};
};

}  // namespace rcmsim::run
