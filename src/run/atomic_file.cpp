#include "rcmsim/run/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rcmsim::run {
namespace {

std::runtime_error ioError(const std::string& path, const char* what) {
  return std::runtime_error(path + ": " + what + " (" + std::strerror(errno) + ")");
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path), tmp_(path + ".tmp") {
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
