//! \file ScratchDirectory.hpp
//! What the tests that write files share: a fresh directory per test, and a tiny file system to fill.
#pragma once

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace trimps_test {

//! A fixture whose directory_ is a fresh, empty directory of the test's own
//! (<tmp>/trimps_test_<pid>/<test name>), removed afterwards unless the test failed, to inspect it.
class ScratchDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = std::filesystem::temp_directory_path() / ("trimps_test_" + std::to_string(getpid())) / info->name();
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(directory_.parent_path());
  }
  std::filesystem::path directory_;
};

//! A tmpfs of the given size ("128k") mounted at path (created) for the object's lifetime: a disk
//! that fills up. Mounting needs root; mounted() says whether it worked (skip the test if not).
class TmpfsMount {
 public:
  TmpfsMount(const std::filesystem::path& path, const std::string& size) : path_(path) {
    std::filesystem::create_directories(path_);
    mounted_ = mount("tmpfs", path_.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~TmpfsMount() {
    if (mounted_) umount2(path_.c_str(), MNT_DETACH);
  }
  TmpfsMount(const TmpfsMount&) = delete;
  TmpfsMount& operator=(const TmpfsMount&) = delete;
  bool mounted() const { return mounted_; }

 private:
  std::filesystem::path path_;
  bool mounted_ = false;
};

}  // namespace trimps_test
