#include "rcmsim/run/atomic_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace rcmsim::run {
namespace {

std::runtime_error ioError(const std::string& path, const char* what) {
  return std::runtime_error(path + ": " + what + " (" + std::strerror(errno) + ")");
}

// what a path that is not a regular file is, in words
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string resolveOutputFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::string p = path;
  for (int depth = 0; depth < 40; ++depth) {
    struct stat st;
    if (lstat(p.c_str(), &st) != 0) return p;  // does not exist (yet): written atomically
    if (S_ISREG(st.st_mode)) return p;
    if (!S_ISLNK(st.st_mode)) {
      throw OutputPathError(path + ": is " + kindOf(st.st_mode) + (p == path ? "" : " (" + p + ")") +
                            "; rcmsim writes regular files only, each under a temporary name "
                            "renamed into place");
    }
    // a link: its target, relative to the link's own folder
    std::error_code ec;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) throw OutputPathError(path + ": cannot read the symbolic link (" + ec.message() + ")");
    p = (target.is_absolute() ? target : fs::path(p).parent_path() / target).lexically_normal().string();
  }
  throw OutputPathError(path + ": too many levels of symbolic links");
}

AtomicFile::AtomicFile(const std::string& path)
    : path_(resolveOutputFile(path)), tmp_(path_ + ".tmp") {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw ioError(tmp_, "cannot open for writing");
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
}

AtomicFile::~AtomicFile() {
  if (f_) {
    std::fclose(f_);
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  if (!f_) throw std::runtime_error(path_ + ": already committed");
  const bool ok = std::fflush(f_) == 0 && !std::ferror(f_);
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok || !closed) {
    std::remove(tmp_.c_str());
    throw ioError(path_, "write failed");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw ioError(path_, "cannot rename into place");
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  if (std::fwrite(content.data(), 1, content.size(), f.stream()) != content.size()) {
    throw ioError(path, "write failed");
  }
  f.commit();
}

}  // namespace rcmsim::run
