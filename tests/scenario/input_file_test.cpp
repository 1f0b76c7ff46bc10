// io::readInputFile (docs/hardening.md): what every reader of rcmsim goes through.
#include "rcmsim/io/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace rcmsim::io {
namespace {

std::string refusal(const std::string& path, std::uintmax_t cap = kMaxInputFileBytes) {
  try {
    (void)readInputFile(path, cap);
  } catch (const InputFileError& e) {
    return e.reason();
  }
  return "(read)";
}

TEST(InputFile, RefusesWhatIsNotARegularFileAndHoldsTheCapWhileReading) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "rcmsim_input_file";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "a.txt").string();
  std::ofstream(file) << "0123456789";
  EXPECT_EQ(readInputFile(file), "0123456789");
  EXPECT_EQ(refusal((dir / "none").string()), "does not exist");
  EXPECT_EQ(refusal(dir.string()), "is a folder, not a file");
  EXPECT_EQ(refusal("/dev/zero"), "is a device, pipe or socket, not a regular file");
  const std::string fifo = (dir / "fifo").string();
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(refusal(fifo), "is a device, pipe or socket, not a regular file");  // and it did not block
  // over the cap by its size: refused before it is read
  EXPECT_EQ(refusal(file, 4), "is 10 bytes, over the cap of 0 MiB on input files");
  // a regular file whose size says 0 but which holds more (procfs): the cap holds while reading
  EXPECT_EQ(refusal("/proc/self/maps", 16), "grew over the cap of 0 MiB on input files");
  EXPECT_NE(refusal("/proc/self/maps"), "grew over the cap of 64 MiB on input files");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rcmsim::io
