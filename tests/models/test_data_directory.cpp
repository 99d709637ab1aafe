// The order in which the reference data directory is found: DPEM_DATA_DIR, then relative to the
// binary (an installed prefix, a build tree inside a checkout), then the folder compiled in.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "dpem/models/data_directory.hpp"

namespace fs = std::filesystem;
using dpem::models::detail::FindDataDirectory;

namespace {

// A fresh folder for one test, removed after it.
class DataDirectorySearch : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("dpem_data_dir_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path Make(const fs::path& relative) {
    fs::create_directories(root_ / relative);
    return root_ / relative;
  }
  void Touch(const fs::path& relative) {
    fs::create_directories((root_ / relative).parent_path());
    std::ofstream(root_ / relative) << "\n";
  }
  fs::path root_;
};

}  // namespace

TEST_F(DataDirectorySearch, TheVariableComesFirstEvenBesideAnInstalledBinary) {
  const fs::path installed = Make("prefix/share/dpem/data");
  const fs::path binary = root_ / "prefix/bin/dpem";
  EXPECT_EQ(FindDataDirectory(nullptr, binary, "/compiled/in"), installed);
  EXPECT_EQ(FindDataDirectory("/from/env", binary, "/compiled/in"), fs::path("/from/env"));
  // Set but empty counts as unset.
  EXPECT_EQ(FindDataDirectory("", binary, "/compiled/in"), installed);
}

TEST_F(DataDirectorySearch, AnInstalledPythonModuleFindsThePrefixFourFoldersUp) {
  const fs::path installed = Make("prefix/share/dpem/data");
  const fs::path module = root_ / "prefix/lib/python3/dist-packages/dpem/_dpem.so";
  EXPECT_EQ(FindDataDirectory(nullptr, module, "/compiled/in"), installed);
}

TEST_F(DataDirectorySearch, ABuildTreeFindsTheDataBesideItsCheckout) {
  Touch("checkout/CMakePresets.json");
  Make("checkout/dp/include/dpem/dp");
  const fs::path beside = Make("shared/data");
  EXPECT_EQ(FindDataDirectory(nullptr, root_ / "checkout/build/release/apps/dpem", "/compiled/in"),
            beside);
  EXPECT_EQ(
      FindDataDirectory("/from/env", root_ / "checkout/build/release/apps/dpem", "/compiled/in"),
      fs::path("/from/env"));
}

TEST_F(DataDirectorySearch, NothingBesideTheBinaryLeavesTheCompiledInFolder) {
  // ../shared/data beside a folder that is no dpem checkout is not taken.
  Make("shared/data");
  Make("elsewhere/bin");
  EXPECT_EQ(FindDataDirectory(nullptr, root_ / "elsewhere/bin/dpem", "/compiled/in"),
            fs::path("/compiled/in"));
  EXPECT_EQ(FindDataDirectory(nullptr, fs::path(), "/compiled/in"), fs::path("/compiled/in"));
}

TEST(DataDirectory, TheTestBinaryIsKnownAndTheVariableWins) {
  EXPECT_TRUE(fs::is_regular_file(dpem::models::detail::BinaryOfThisCode()));
  const char* saved = std::getenv("DPEM_DATA_DIR");
  const std::string restore = saved != nullptr ? saved : "";
  ::setenv("DPEM_DATA_DIR", "/some/data", 1);
  EXPECT_EQ(dpem::models::DataDirectory(), fs::path("/some/data"));
  if (saved != nullptr) {
    ::setenv("DPEM_DATA_DIR", restore.c_str(), 1);
  } else {
    ::unsetenv("DPEM_DATA_DIR");
  }
}
