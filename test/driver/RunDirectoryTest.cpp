//! \file RunDirectoryTest.cpp
//! RunDirectory: which files are a run's, and the fresh, overwrite and restart checks, on a
//! directory laid out by hand (a run's files, a preview's, and a user's among them).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Teuchos_DefaultComm.hpp>

#include "ScratchDirectory.hpp"
#include "trimps/case/CaseError.hpp"
#include "trimps/driver/RunDirectory.hpp"

namespace {

namespace fs = std::filesystem;
using trimps::RunDirectoryMode;

class RunDirectoryTest : public trimps_test::ScratchDirectoryTest {
 protected:
  void touch(const std::string& name) const {
    fs::create_directories((directory_ / name).parent_path());
    std::ofstream(directory_ / name) << name;
  }
  void prepare(RunDirectoryMode mode) const {
    trimps::prepareRunDirectory(directory_.string(), mode, *Teuchos::DefaultComm<int>::getComm());
  }
  // A finished run's files, a preview, and files of the user's, some inside the run's folders.
  void layOutRunAndUserFiles() const {
    for (const char* name : {"particles.xdmf", "probes.csv", "sensors.csv", "steps.csv", "summary.json",
                             "summary.json.tmp", "snapshots/snapshot_000000.h5", "snapshots/snapshot_1234567.h5",
                             "checkpoints/state_000010.h5", "checkpoints/rank1/part.bin"}) {
      touch(name);
    }
    for (const char* name : {"preview.png", "preview.h5", "preview.xdmf", "notes.txt", "snapshots/snapshot_1.h5",
                             "snapshots/README", "probes.csv.orig", "plots/fig.png"}) {
      touch(name);
    }
  }
};

const std::vector<std::string> runFiles = {"checkpoints/rank1/part.bin",
                                           "checkpoints/state_000010.h5",
                                           "particles.xdmf",
                                           "probes.csv",
                                           "sensors.csv",
                                           "snapshots/snapshot_000000.h5",
                                           "snapshots/snapshot_1234567.h5",
                                           "steps.csv",
                                           "summary.json",
                                           "summary.json.tmp"};

TEST_F(RunDirectoryTest, ListsTheRunsFilesAndThePreviewsApart) {
  layOutRunAndUserFiles();
  EXPECT_EQ(trimps::listRunFiles(directory_.string()), runFiles);
  EXPECT_EQ(trimps::listPreviewFiles(directory_.string()),
            (std::vector<std::string>{"preview.png", "preview.h5", "preview.xdmf"}));
  EXPECT_TRUE(trimps::listRunFiles((directory_ / "absent").string()).empty());
}

TEST_F(RunDirectoryTest, AFreshRunAcceptsAnEmptyDirectoryAPreviewAndTheUsersFiles) {
  EXPECT_NO_THROW(prepare(RunDirectoryMode::Fresh));
  touch("preview.png");
  touch("notes.txt");
  fs::create_directories(directory_ / "snapshots");  // empty: no run's file
  EXPECT_NO_THROW(prepare(RunDirectoryMode::Fresh));
  EXPECT_NO_THROW(trimps::prepareRunDirectory((directory_ / "absent").string(), RunDirectoryMode::Fresh,
                                              *Teuchos::DefaultComm<int>::getComm()));
}

TEST_F(RunDirectoryTest, AFreshRunRefusesAnotherRunsFilesNamingTheDirectoryAndTheWaysOut) {
  touch("checkpoints/anything");
  try {
    prepare(RunDirectoryMode::Fresh);
    FAIL() << "no CaseError";
  } catch (const trimps::CaseError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(directory_.string()), std::string::npos) << message;
    EXPECT_NE(message.find("checkpoints/anything"), std::string::npos) << message;
    for (const char* option : {"--overwrite", "--restart", "--output"})
      EXPECT_NE(message.find(option), std::string::npos) << message;
  }
  EXPECT_TRUE(fs::exists(directory_ / "checkpoints" / "anything"));
}

TEST_F(RunDirectoryTest, OverwriteRemovesOnlyTheRunsFilesAndTheFoldersItEmptied) {
  layOutRunAndUserFiles();
  prepare(RunDirectoryMode::Overwrite);
  EXPECT_TRUE(trimps::listRunFiles(directory_.string()).empty());
  EXPECT_FALSE(fs::exists(directory_ / "checkpoints"));
  for (const char* name : {"preview.png", "preview.h5", "preview.xdmf", "notes.txt", "snapshots/snapshot_1.h5",
                           "snapshots/README", "probes.csv.orig", "plots/fig.png"}) {
    EXPECT_TRUE(fs::is_regular_file(directory_ / name)) << name;
  }
  EXPECT_TRUE(fs::is_directory(directory_));
}

TEST_F(RunDirectoryTest, RestartNeedsTheRunsFilesAndKeepsThem) {
  touch("notes.txt");
  EXPECT_THROW(prepare(RunDirectoryMode::Restart), trimps::CaseError);
  layOutRunAndUserFiles();
  EXPECT_NO_THROW(prepare(RunDirectoryMode::Restart));
  EXPECT_EQ(trimps::listRunFiles(directory_.string()), runFiles);
}

}  // namespace
