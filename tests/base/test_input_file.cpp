// base::ReadInputFile: the whole file, or base::InputFileError naming the path and what is wrong
// (the limits every input file of dpem is read within).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "dpem/base/input_file.hpp"

namespace fs = std::filesystem;

namespace {

// A file of this process's own in the temporary folder; each test removes what it writes.
fs::path Scratch(const std::string& name) {
  return fs::temp_directory_path() / ("dpem_input_file_" + std::to_string(::getpid()) + "_" + name);
}

// The message of the error ReadInputFile throws, "" when it throws none.
std::string Error(const fs::path& p) {
  try {
    dpem::base::ReadInputFile(p);
  } catch (const dpem::base::InputFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InputFile, ReadsTheWholeFileWithItsBytesAsTheyAre) {
  const std::string text("a,b\n1,2\r\n\0x", 12);
  const fs::path file = Scratch("t.csv");
  std::ofstream(file, std::ios::binary) << text;
  EXPECT_EQ(dpem::base::ReadInputFile(file), text);
  fs::remove(file);
}

TEST(InputFile, RefusesWhatIsNoFileOrTooLongNamingIt) {
  EXPECT_NE(Error(Scratch("absent.csv")).find("absent.csv: cannot open"), std::string::npos);
  EXPECT_NE(Error(fs::temp_directory_path()).find("is a folder, expected a file"),
            std::string::npos);
  EXPECT_NE(Error("/dev/zero").find("/dev/zero: is not a regular file"), std::string::npos);
  // 16 MiB and one byte, sparse: one past the limit; the limit itself is read.
  const fs::path big = Scratch("big.csv");
  std::ofstream(big).close();
  fs::resize_file(big, (std::uintmax_t{16} << 20) + 1);
  EXPECT_NE(Error(big).find("16777217 bytes"), std::string::npos) << Error(big);
  fs::resize_file(big, std::uintmax_t{16} << 20);
  EXPECT_EQ(Error(big), "");
  fs::remove(big);
}
