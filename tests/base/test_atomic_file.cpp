// base::WriteFileAtomically and its pieces: the file whole or the previous one untouched, no
// temporary left behind, errors that name the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dpem/base/atomic_file.hpp"

namespace fs = std::filesystem;

namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dpem_atomic_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // The folder's entries other than `keep`.
  int Others(const fs::path& folder, const std::string& keep) const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(folder)) n += e.path().filename() != keep;
    return n;
  }
  fs::path dir_;
};

TEST_F(AtomicFile, TheTemporaryLiesBesideTheDestination) {
  const fs::path t = dpem::base::TemporaryNameFor(dir_ / "summary.json");
  EXPECT_EQ(t.parent_path(), dir_);
  EXPECT_EQ(t.filename().string(), "summary.json.tmp." + std::to_string(::getpid()));
}

TEST_F(AtomicFile, WritesTheWholeContentCreatingTheFolders) {
  const fs::path p = dir_ / "a" / "b" / "out.txt";
  const std::string content = std::string(1 << 20, 'x') + "end\n";  // 1 MiB and a tail
  dpem::base::WriteFileAtomically(p, content);
  EXPECT_EQ(Read(p), content);
  EXPECT_EQ(Others(p.parent_path(), "out.txt"), 0);  // no temporary left
}

TEST_F(AtomicFile, ReplacesAnEarlierFileWhole) {
  const fs::path p = dir_ / "out.txt";
  dpem::base::WriteFileAtomically(p, "a long first version\n");
  dpem::base::WriteFileAtomically(p, "short\n");
  EXPECT_EQ(Read(p), "short\n");
}

TEST_F(AtomicFile, AFailedRenameKeepsWhatWasThereAndRemovesTheTemporary) {
  // The destination is a non-empty folder: the rename onto it fails.
  const fs::path p = dir_ / "taken";
  fs::create_directories(p / "inside");
  try {
    dpem::base::WriteFileAtomically(p, "content\n");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.string()), std::string::npos) << m;
    EXPECT_NE(m.find("cannot replace the file"), std::string::npos) << m;
  }
  EXPECT_TRUE(fs::is_directory(p / "inside"));
  EXPECT_EQ(Others(dir_, "taken"), 0);  // no temporary left
}

TEST_F(AtomicFile, AFolderThatCannotBeCreatedIsNamed) {
  std::ofstream(dir_ / "file") << "a file, not a folder\n";
  const fs::path p = dir_ / "file" / "out.txt";
  try {
    dpem::base::WriteFileAtomically(p, "content\n");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir_ / "file").string() + ": cannot create the folder"), std::string::npos)
        << m;
  }
  EXPECT_EQ(Read(dir_ / "file"), "a file, not a folder\n");
}

}  // namespace
