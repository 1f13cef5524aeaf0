//! \file SnapshotWriterTest.cpp
//! SnapshotWriter: every dataset read back bit for bit with the HDF5 C API, the XDMF index, the
//! byte-for-byte determinism of the files, and the error reports.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <Teuchos_DefaultComm.hpp>

#include "ScratchDirectory.hpp"
#include "SnapshotFileReader.hpp"
#include "trimps/io/ParticleFile.hpp"
#include "trimps/io/SnapshotWriter.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace {

namespace fs = std::filesystem;
using trimps_test::bitsOf;
using trimps_test::readDataset;
using trimps_test::readTimeAttribute;

//! These tests run on one rank: the program's whole communicator is that rank (the collective
//! behaviour is tested on several ranks in SnapshotWriterMpiTest.cpp).
Teuchos::RCP<const Teuchos::Comm<int>> comm() { return Teuchos::DefaultComm<int>::getComm(); }

//! A fresh directory per test, removed afterwards unless the test failed (to inspect its files).
class SnapshotWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() / ("trimps_test_io_" + std::to_string(getpid())) / info->name();
    fs::remove_all(directory_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(directory_.parent_path());
  }
  fs::path directory_;
};

//! n particles with ids 10, 20, ..., 10 n in zigzag order (largest, smallest, second largest, ...) and
//! values that a lossy write would alter: thirds, subnormals, a negative zero and a NaN.
//! variant changes the values.
trimps::HostParticles<2> makeParticles(int n, int variant) {
  trimps::HostParticles<2> p(n);
  for (int i = 0; i < n; ++i) {
    const long long idRank = i % 2 == 0 ? n - 1 - i / 2 : i / 2;
    const long long id = 10 * idRank + 10;
    p.globalId(i) = id;
    p.position(i, 0) = static_cast<double>(id) / 3.0 + variant;
    p.position(i, 1) = -static_cast<double>(id) / 7.0;
    p.velocity(i, 0) = 1e-310 * static_cast<double>(id);
    p.velocity(i, 1) = variant - 0.1 * static_cast<double>(i);
    p.pressure(i) = 101325.0 / static_cast<double>(id + variant);
    p.numberDensity(i) = 6.0 + 1.0 / static_cast<double>(id);
    p.kind(i) = static_cast<int>(id / 10 % 3);
    p.freeSurface(i) = static_cast<int>(id / 10 % 2);
  }
  p.pressure(0) = -0.0;
  p.numberDensity(n - 1) = std::numeric_limits<double>::quiet_NaN();
  return p;
}

//! Input rows in increasing global id: the order the snapshot rows must have.
std::vector<int> rowsById(const trimps::HostParticles<2>& p) {
  std::vector<int> rows(static_cast<std::size_t>(p.size()));
  for (int i = 0; i < p.size(); ++i) rows[i] = i;
  std::sort(rows.begin(), rows.end(), [&](int a, int b) { return p.globalId(a) < p.globalId(b); });
  return rows;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

//! The values of every occurrence of attribute="..." in the text, in order.
std::vector<std::string> xmlAttributeValues(const std::string& text, const std::string& attribute) {
  std::vector<std::string> values;
  const std::string key = " " + attribute + "=\"";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    const std::size_t begin = at + key.size();
    values.push_back(text.substr(begin, text.find('"', begin) - begin));
  }
  return values;
}

void expectSnapshotMatches(const std::string& path, const trimps::HostParticles<2>& p, double time) {
  SCOPED_TRACE(path);
  const std::vector<int> rows = rowsById(p);
  const hsize_t n = static_cast<hsize_t>(p.size());

  const auto coordinates = readDataset<double>(path, "coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  const auto velocity = readDataset<double>(path, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  const auto pressure = readDataset<double>(path, "pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  const auto numberDensity = readDataset<double>(path, "number_density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  const auto kind = readDataset<int>(path, "kind", H5T_STD_I32LE, H5T_NATIVE_INT);
  const auto freeSurface = readDataset<int>(path, "free_surface", H5T_STD_I32LE, H5T_NATIVE_INT);
  const auto id = readDataset<long long>(path, "id", H5T_STD_I64LE, H5T_NATIVE_LLONG);
  const auto connectivity = readDataset<int>(path, "connectivity", H5T_STD_I32LE, H5T_NATIVE_INT);

  const std::vector<hsize_t> table{n, 2}, column{n};
  EXPECT_EQ(coordinates.dims, table);
  EXPECT_EQ(velocity.dims, table);
  for (const auto* dims : {&pressure.dims, &numberDensity.dims}) EXPECT_EQ(*dims, column);
  for (const auto* dims : {&kind.dims, &freeSurface.dims, &connectivity.dims}) EXPECT_EQ(*dims, column);
  EXPECT_EQ(id.dims, column);
  EXPECT_TRUE(coordinates.fileTypeMatches && velocity.fileTypeMatches && pressure.fileTypeMatches &&
              numberDensity.fileTypeMatches && kind.fileTypeMatches && freeSurface.fileTypeMatches &&
              id.fileTypeMatches && connectivity.fileTypeMatches);
  if (id.values.size() != n || coordinates.values.size() != 2 * n) return;

  for (std::size_t row = 0; row < rows.size(); ++row) {
    const int i = rows[row];
    SCOPED_TRACE("row " + std::to_string(row));
    EXPECT_EQ(id.values[row], p.globalId(i));
    EXPECT_EQ(bitsOf(coordinates.values[2 * row]), bitsOf(p.position(i, 0)));
    EXPECT_EQ(bitsOf(coordinates.values[2 * row + 1]), bitsOf(p.position(i, 1)));
    EXPECT_EQ(bitsOf(velocity.values[2 * row]), bitsOf(p.velocity(i, 0)));
    EXPECT_EQ(bitsOf(velocity.values[2 * row + 1]), bitsOf(p.velocity(i, 1)));
    EXPECT_EQ(bitsOf(pressure.values[row]), bitsOf(p.pressure(i)));
    EXPECT_EQ(bitsOf(numberDensity.values[row]), bitsOf(p.numberDensity(i)));
    EXPECT_EQ(kind.values[row], p.kind(i));
    EXPECT_EQ(freeSurface.values[row], p.freeSurface(i));
    EXPECT_EQ(connectivity.values[row], static_cast<int>(row));
  }
  for (std::size_t row = 1; row < rows.size(); ++row) EXPECT_LT(id.values[row - 1], id.values[row]);
  EXPECT_EQ(bitsOf(readTimeAttribute(path)), bitsOf(time));
}

TEST_F(SnapshotWriterTest, RoundTripsEveryDatasetBitForBitSortedById) {
  const trimps::HostParticles<2> first = makeParticles(7, 0), second = makeParticles(8, 1);
  const double firstTime = 0.0, secondTime = 1.0 / 3.0;
  trimps::SnapshotWriter writer(directory_.string(), comm());
  EXPECT_EQ(writer.snapshotCount(), 0);
  writer.write(first, firstTime);
  writer.write(second, secondTime);
  EXPECT_EQ(writer.snapshotCount(), 2);
  EXPECT_EQ(writer.snapshotPath(1), (directory_ / "snapshots" / "snapshot_000001.h5").string());

  expectSnapshotMatches((directory_ / "snapshots" / "snapshot_000000.h5").string(), first, firstTime);
  expectSnapshotMatches((directory_ / "snapshots" / "snapshot_000001.h5").string(), second, secondTime);
}

TEST_F(SnapshotWriterTest, XdmfListsEverySnapshotWithRelativePathsAndExactTimes) {
  const double times[] = {0.1, 2.5e-3 / 3.0};
  trimps::SnapshotWriter writer(directory_.string(), comm());
  EXPECT_EQ(writer.xdmfPath(), (directory_ / "particles.xdmf").string());

  writer.write(makeParticles(5, 0), times[0]);
  const std::string afterOne = readText(writer.xdmfPath());
  EXPECT_EQ(xmlAttributeValues(afterOne, "CollectionType"), std::vector<std::string>{"Temporal"});
  EXPECT_EQ(xmlAttributeValues(afterOne, "GridType").size(), 2u);  // the collection and one grid

  writer.write(makeParticles(6, 1), times[1]);
  const std::string xdmf = readText(writer.xdmfPath());
  EXPECT_EQ(xmlAttributeValues(xdmf, "GridType"), (std::vector<std::string>{"Collection", "Uniform", "Uniform"}));
  EXPECT_EQ(xmlAttributeValues(xdmf, "NumberOfElements"), (std::vector<std::string>{"5", "6"}));
  EXPECT_EQ(xmlAttributeValues(xdmf, "TopologyType"), (std::vector<std::string>{"Polyvertex", "Polyvertex"}));
  EXPECT_EQ(xmlAttributeValues(xdmf, "GeometryType"), (std::vector<std::string>{"XY", "XY"}));
  const std::vector<std::string> timeValues = xmlAttributeValues(xdmf, "Value");
  ASSERT_EQ(timeValues.size(), 2u);
  for (int s = 0; s < 2; ++s) EXPECT_EQ(bitsOf(std::strtod(timeValues[s].c_str(), nullptr)), bitsOf(times[s]));

  const std::vector<std::string> attributes = xmlAttributeValues(xdmf, "Name");
  for (const char* name : {"pressure", "velocity", "number_density", "kind", "free_surface", "id"}) {
    EXPECT_EQ(std::count(attributes.begin(), attributes.end(), name), 2) << name;
  }
  EXPECT_NE(xdmf.find(">snapshots/snapshot_000001.h5:/coordinates<"), std::string::npos);
  EXPECT_NE(xdmf.find(">snapshots/snapshot_000001.h5:/velocity<"), std::string::npos);
  EXPECT_EQ(xdmf.find(directory_.string()), std::string::npos) << "the index must not hold absolute paths";
  EXPECT_FALSE(fs::exists(writer.xdmfPath() + ".tmp"));
}

TEST_F(SnapshotWriterTest, OtherNamesLeaveTheRunFilesAlone) {
  // The preview's names: its own index and one file beside it, no snapshots folder.
  const trimps::HostParticles<2> particles = makeParticles(4, 0);
  trimps::SnapshotWriter writer(directory_.string(), comm(),
                                {"preview.xdmf", [](int) { return std::string("preview.h5"); }});
  writer.write(particles, 0.0);
  EXPECT_EQ(writer.xdmfPath(), (directory_ / "preview.xdmf").string());
  EXPECT_EQ(writer.snapshotPath(0), (directory_ / "preview.h5").string());
  expectSnapshotMatches(writer.snapshotPath(0), particles, 0.0);
  const std::string xdmf = readText(writer.xdmfPath());
  EXPECT_NE(xdmf.find(">preview.h5:/coordinates<"), std::string::npos);
  EXPECT_EQ(xmlAttributeValues(xdmf, "Name").front(), "particles");
  EXPECT_FALSE(fs::exists(directory_ / "particles.xdmf"));
  EXPECT_FALSE(fs::exists(directory_ / "snapshots"));
}

TEST_F(SnapshotWriterTest, SameInputGivesByteIdenticalFiles) {
  const trimps::HostParticles<2> particles = makeParticles(11, 0);
  trimps::SnapshotWriter first((directory_ / "first").string(), comm());
  first.write(particles, 0.25);
  // HDF5 object headers record times to the second; a later write must still match.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  trimps::SnapshotWriter second((directory_ / "second").string(), comm());
  second.write(particles, 0.25);

  const std::string firstBytes = readText(first.snapshotPath(0)), secondBytes = readText(second.snapshotPath(0));
  EXPECT_FALSE(firstBytes.empty());
  EXPECT_TRUE(firstBytes == secondBytes) << "snapshot files differ";
  EXPECT_EQ(readText(first.xdmfPath()), readText(second.xdmfPath()));
}

TEST_F(SnapshotWriterTest, WritesAnEmptyParticleSet) {
  trimps::SnapshotWriter writer(directory_.string(), comm());
  writer.write(makeParticles(1, 0), 0.0);
  trimps::HostParticles<2> empty;
  empty.position = trimps::VectorView<2>::HostMirror("position", 0);
  empty.velocity = trimps::VectorView<2>::HostMirror("velocity", 0);
  empty.pressure = trimps::ScalarView::HostMirror("pressure", 0);
  empty.numberDensity = trimps::ScalarView::HostMirror("numberDensity", 0);
  empty.kind = trimps::IntView::HostMirror("kind", 0);
  empty.freeSurface = trimps::IntView::HostMirror("freeSurface", 0);
  empty.globalId = trimps::GlobalIdView::HostMirror("globalId", 0);
  writer.write(empty, 1.0);
  const auto pressure = readDataset<double>(writer.snapshotPath(1), "pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  EXPECT_EQ(pressure.dims, std::vector<hsize_t>{0});
  EXPECT_EQ(xmlAttributeValues(readText(writer.xdmfPath()), "NumberOfElements"), (std::vector<std::string>{"1", "0"}));
}

TEST_F(SnapshotWriterTest, RefusesANonFiniteTime) {
  trimps::SnapshotWriter writer(directory_.string(), comm());
  EXPECT_THROW(writer.write(makeParticles(2, 0), std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(writer.write(makeParticles(2, 0), std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_EQ(writer.snapshotCount(), 0);
  EXPECT_FALSE(fs::exists(writer.snapshotPath(0)));
}

TEST_F(SnapshotWriterTest, RefusesANullCommunicator) {
  EXPECT_THROW(trimps::SnapshotWriter(directory_.string(), Teuchos::null), std::invalid_argument);
}

TEST_F(SnapshotWriterTest, CreatesMissingParentDirectories) {
  const fs::path nested = directory_ / "a" / "b" / "run";
  trimps::SnapshotWriter writer(nested.string(), comm());
  EXPECT_TRUE(fs::is_directory(nested / "snapshots"));
}

TEST_F(SnapshotWriterTest, ConstructorNamesADirectoryItCannotCreate) {
  fs::create_directories(directory_);
  const fs::path blocker = directory_ / "file";
  std::ofstream(blocker) << "not a directory";
  try {
    trimps::SnapshotWriter writer(blocker.string(), comm());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(blocker.string()), std::string::npos) << error.what();
  }
}

TEST_F(SnapshotWriterTest, WriteFailureNamesTheFileAndTheHdf5Call) {
  trimps::SnapshotWriter writer(directory_.string(), comm());
  fs::remove_all(directory_ / "snapshots");
  // The failure is expected: keep HDF5's error stack out of the test log.
  H5E_auto2_t printer = nullptr;
  void* printerData = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &printer, &printerData);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    writer.write(makeParticles(3, 0), 0.0);
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(writer.snapshotPath(0)), std::string::npos) << message;
    EXPECT_NE(message.find("H5Fcreate"), std::string::npos) << message;
  }
  H5Eset_auto2(H5E_DEFAULT, printer, printerData);
  EXPECT_EQ(writer.snapshotCount(), 0);
  EXPECT_FALSE(fs::exists(writer.xdmfPath()));
}

TEST_F(SnapshotWriterTest, FullDiskLeavesNoPartialFileAndPrintsNoHdf5Stack) {
  // A full disk, made by a 128 kB tmpfs (mounting it needs root; elsewhere the test is skipped).
  const fs::path disk = directory_ / "disk";
  const trimps_test::TmpfsMount tmpfs(disk, "128k");
  if (!tmpfs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here";
  trimps::SnapshotWriter writer((disk / "run").string(), comm());
  writer.write(makeParticles(3, 0), 0.0);
  // 20 000 particles take 1.4 MB: the write fails part way.
  ::testing::internal::CaptureStderr();
  std::string message;
  try {
    writer.write(makeParticles(20000, 1), 0.5);
  } catch (const std::runtime_error& error) {
    message = error.what();
  }
  const std::string printed = ::testing::internal::GetCapturedStderr();
  ASSERT_FALSE(message.empty()) << "expected std::runtime_error";
  EXPECT_NE(message.find(writer.snapshotPath(1)), std::string::npos) << message;
  EXPECT_NE(message.find("bytes free on its file system"), std::string::npos) << message;
  EXPECT_EQ(printed, "") << "HDF5 printed its error stack";
  EXPECT_FALSE(fs::exists(writer.snapshotPath(1))) << "the partial snapshot was left";
  EXPECT_TRUE(fs::exists(writer.snapshotPath(0)));
  EXPECT_EQ(writer.snapshotCount(), 1);
}

// A checkpoint's file: the snapshot's datasets plus the owner of each particle and byte strings,
// all read back exactly whatever order the block was given in.
TEST_F(SnapshotWriterTest, ParticleFileKeepsOwnersAndTextsExactly) {
  fs::create_directories(directory_);
  const trimps::HostParticles<2> p = makeParticles(7, 1);
  std::vector<int> owner(7);
  for (int i = 0; i < 7; ++i) owner[i] = static_cast<int>(p.globalId(i) / 10 % 4);
  trimps::ParticleFileExtras extras;
  extras.owner = &owner;
  const std::string state = "{\"time\": 0.25, \"nan\": \"nan\"}";
  const std::string caseText = "trimps:  # \xc3\x89tude de la plage\n  method: MPS\n";
  extras.texts = {{"state", state}, {"case", caseText}, {"empty", ""}};
  const std::string path = (directory_ / "checkpoint.h5").string();
  EXPECT_EQ(trimps::writeParticleFile(path, p, 0.25, comm(), extras), 7);

  const trimps::ParticleFileContents<2> back = trimps::readParticleFile<2>(path, {"state", "case", "empty", "absent"});
  EXPECT_EQ(bitsOf(back.time), bitsOf(0.25));
  EXPECT_EQ(back.texts.at("state"), state);
  EXPECT_EQ(back.texts.at("case"), caseText);
  EXPECT_EQ(back.texts.at("empty"), "");
  EXPECT_EQ(back.texts.count("absent"), 0u);
  ASSERT_EQ(back.particles.size(), 7);
  ASSERT_EQ(back.owner.size(), 7u);
  const std::vector<int> rows = rowsById(p);
  for (int row = 0; row < 7; ++row) {
    const int i = rows[row];
    EXPECT_EQ(back.particles.globalId(row), p.globalId(i));
    EXPECT_EQ(back.owner[row], owner[i]);
    EXPECT_EQ(bitsOf(back.particles.position(row, 0)), bitsOf(p.position(i, 0)));
    EXPECT_EQ(bitsOf(back.particles.position(row, 1)), bitsOf(p.position(i, 1)));
    EXPECT_EQ(bitsOf(back.particles.velocity(row, 0)), bitsOf(p.velocity(i, 0)));
    EXPECT_EQ(bitsOf(back.particles.velocity(row, 1)), bitsOf(p.velocity(i, 1)));
    EXPECT_EQ(bitsOf(back.particles.pressure(row)), bitsOf(p.pressure(i)));
    EXPECT_EQ(bitsOf(back.particles.numberDensity(row)), bitsOf(p.numberDensity(i)));
    EXPECT_EQ(back.particles.kind(row), p.kind(i));
    EXPECT_EQ(back.particles.freeSurface(row), p.freeSurface(i));
  }
  EXPECT_THROW(trimps::readParticleFile<2>((directory_ / "none.h5").string()), std::runtime_error);
}

// A restarted run's writer continues the series: the snapshots written after the checkpoint go, and
// the index and the next files are those of a writer that never stopped.
TEST_F(SnapshotWriterTest, ResumedSeriesMatchesAnUninterruptedOne) {
  const fs::path straight = directory_ / "straight", resumed = directory_ / "resumed";
  {
    trimps::SnapshotWriter writer(straight.string(), comm());
    for (int k = 0; k < 3; ++k) writer.write(makeParticles(4, k), 0.1 * k);
  }
  trimps::SnapshotSeries atCheckpoint;
  {
    trimps::SnapshotWriter writer(resumed.string(), comm());
    for (int k = 0; k < 2; ++k) writer.write(makeParticles(4, k), 0.1 * k);
    atCheckpoint = writer.series();
    writer.write(makeParticles(4, 7), 0.15);  // after the checkpoint: lost with the run
    writer.write(makeParticles(4, 8), 0.18);
  }
  EXPECT_EQ(atCheckpoint.count, 2);
  trimps::SnapshotWriter writer(resumed.string(), comm(), atCheckpoint);
  EXPECT_FALSE(fs::exists(writer.snapshotPath(2))) << "a snapshot from after the checkpoint was left";
  EXPECT_FALSE(fs::exists(writer.snapshotPath(3))) << "a snapshot from after the checkpoint was left";
  writer.write(makeParticles(4, 2), 0.2);
  EXPECT_EQ(writer.snapshotCount(), 3);
  EXPECT_EQ(readText(writer.xdmfPath()), readText(straight / "particles.xdmf"));
  for (int k = 0; k < 3; ++k) {
    const std::string name = "snapshots/snapshot_00000" + std::to_string(k) + ".h5";
    EXPECT_EQ(readText(resumed / name), readText(straight / name)) << name;
  }
}

}  // namespace
