// Files that appear under their final name only once they are complete.
#pragma once

#include <cstdio>
#include <string>

namespace rcmsim::run {

/// Writes `content` to `path` atomically: to "<path>.tmp" first, flushed, then renamed.
/// Throws std::runtime_error naming the path when any step fails.
void writeFileAtomically(const std::string& path, const std::string& content);

/// A FILE* stream written under "<path>.tmp" and renamed to `path` by commit(). If the object is
/// destroyed without commit(), the temporary file is removed, so a half-written result never
/// appears under its final name.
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
