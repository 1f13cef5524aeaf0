//! \file SnapshotWriterMpiTest.cpp
//! SnapshotWriter on several ranks (registered for 3): a collective write of blocks split across the
//! ranks gives the same snapshot, dataset for dataset and bit for bit, as one rank writing every
//! particle; and every error is thrown on every rank alike, none leaving a rank waiting.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_DefaultSerialComm.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "SnapshotFileReader.hpp"
#include "trimps/io/SnapshotWriter.hpp"
#include "trimps/particles/ParticleSet.hpp"

#ifndef TRIMPS_IO_TEST_OUTPUT_DIR
#error "TRIMPS_IO_TEST_OUTPUT_DIR must name the test output directory (set by test/io/CMakeLists.txt)"
#endif

namespace {

namespace fs = std::filesystem;
using trimps_test::bitsOf;
using trimps_test::Dataset;
using trimps_test::readSnapshotFile;
using trimps_test::SnapshotFile;

using Comm = Teuchos::Comm<int>;

constexpr long long stateSize = 1000;
const double snapshotTimes[2] = {0.0, 0.1 + 1.0 / 3.0};

//! The test program's communicator: every rank mpirun started.
Teuchos::RCP<const Comm> world() { return Teuchos::DefaultComm<int>::getComm(); }

//! A fresh directory per test under the build tree: rank 0 removes what an earlier run left, then
//! every rank waits for it. The files stay afterwards, for a look at them.
class SnapshotWriterMpiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    comm_ = world();
    rank_ = comm_->getRank();
    ranks_ = comm_->getSize();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::path(TRIMPS_IO_TEST_OUTPUT_DIR) / info->name();
    if (rank_ == 0) fs::remove_all(directory_);
    comm_->barrier();
  }

  Teuchos::RCP<const Comm> comm_;
  int rank_ = 0;
  int ranks_ = 1;
  fs::path directory_;
};

//! The fields of particle id in snapshot variant: a function of the id only, so that every rank
//! computes the same values for its own rows. Doubles that a lossy path (a float conversion, a text
//! round trip) would alter, with a negative zero, subnormals, an infinity and a NaN among them.
struct Fields {
  double x, y, u, v, pressure, numberDensity;
  int kind, freeSurface;
};
Fields fieldsOf(long long id, int variant) {
  const double d = static_cast<double>(id);
  Fields f;
  f.x = std::sqrt(d + 2.0) / 3.0 + variant;
  f.y = -std::exp(-d / 97.0) * (1.0 + 1e-13 * variant);
  f.u = std::sin(0.37 * d + variant);
  f.v = 1e-310 * d - variant;
  f.pressure = id == 0 ? -0.0 : 101325.0 / (d + variant + 1.0 / 7.0);
  f.numberDensity = id == stateSize / 2 ? std::numeric_limits<double>::quiet_NaN() : 6.0 + 1.0 / (d + 7.0);
  if (id == stateSize - 1) f.u = std::numeric_limits<double>::infinity();
  f.kind = static_cast<int>((7 * id + variant) % 3);
  f.freeSurface = static_cast<int>(id / 3 % 2);
  return f;
}

//! The particles with the given ids, in the given order.
trimps::HostParticles<2> particlesWithIds(const std::vector<long long>& ids, int variant) {
  trimps::HostParticles<2> p = trimps::HostParticles<2>(static_cast<int>(ids.size()));
  for (int i = 0; i < p.size(); ++i) {
    const Fields f = fieldsOf(ids[i], variant);
    p.globalId(i) = ids[i];
    p.position(i, 0) = f.x;
    p.position(i, 1) = f.y;
    p.velocity(i, 0) = f.u;
    p.velocity(i, 1) = f.v;
    p.pressure(i) = f.pressure;
    p.numberDensity(i) = f.numberDensity;
    p.kind(i) = f.kind;
    p.freeSurface(i) = f.freeSurface;
  }
  return p;
}

//! Ids first .. last - 1 in an order fixed by seed (Fisher-Yates on mt19937, whose output the
//! standard fixes), so that the writer has to sort each block itself.
std::vector<long long> shuffledIds(long long first, long long last, unsigned seed) {
  std::vector<long long> ids(static_cast<std::size_t>(last - first));
  std::iota(ids.begin(), ids.end(), first);
  std::mt19937 generator(seed);
  for (std::size_t i = ids.size(); i > 1; --i) std::swap(ids[i - 1], ids[generator() % i]);
  return ids;
}

//! Rank r holds ids bounds[r] .. bounds[r + 1] - 1: uneven blocks, rank r's about 2 r + 1 shares
//! (111, 333 and 556 particles on 3 ranks).
std::vector<long long> unevenBounds(int ranks) {
  std::vector<long long> bounds(static_cast<std::size_t>(ranks) + 1);
  for (int r = 0; r <= ranks; ++r) bounds[r] = stateSize * r * r / (static_cast<long long>(ranks) * ranks);
  return bounds;
}

//! The uneven blocks of one rank fewer, with an empty block inserted for rank emptyRank.
std::vector<long long> boundsWithEmptyRank(int ranks, int emptyRank) {
  std::vector<long long> bounds = unevenBounds(ranks - 1);
  bounds.insert(bounds.begin() + emptyRank, bounds[emptyRank]);
  return bounds;
}

//! What the snapshot of the whole state must hold: every particle in increasing id.
SnapshotFile expectedSnapshot(int variant, double time) {
  const hsize_t n = static_cast<hsize_t>(stateSize);
  SnapshotFile s;
  for (Dataset<double>* d : {&s.coordinates, &s.velocity}) d->dims = {n, 2};
  for (Dataset<double>* d : {&s.pressure, &s.numberDensity}) d->dims = {n};
  for (Dataset<int>* d : {&s.kind, &s.freeSurface, &s.connectivity}) d->dims = {n};
  s.id.dims = {n};
  for (long long id = 0; id < stateSize; ++id) {
    const Fields f = fieldsOf(id, variant);
    s.coordinates.values.insert(s.coordinates.values.end(), {f.x, f.y});
    s.velocity.values.insert(s.velocity.values.end(), {f.u, f.v});
    s.pressure.values.push_back(f.pressure);
    s.numberDensity.values.push_back(f.numberDensity);
    s.kind.values.push_back(f.kind);
    s.freeSurface.values.push_back(f.freeSurface);
    s.connectivity.values.push_back(static_cast<int>(id));
    s.id.values.push_back(id);
  }
  s.time = time;
  return s;
}

//! Equal shapes and bit-identical values (so a NaN equals itself and -0.0 differs from 0.0).
template <class Value>
void expectIdentical(const Dataset<Value>& actual, const Dataset<Value>& expected, const char* name) {
  EXPECT_EQ(actual.dims, expected.dims) << name;
  ASSERT_EQ(actual.values.size(), expected.values.size()) << name;
  for (std::size_t i = 0; i < actual.values.size(); ++i) {
    if (std::memcmp(&actual.values[i], &expected.values[i], sizeof(Value)) != 0) {
      ADD_FAILURE() << name << "[" << i << "]: " << actual.values[i] << " instead of " << expected.values[i];
      return;  // one report per dataset is enough
    }
  }
}

//! actual must have every documented file type, and expected's shapes and values.
void expectIdentical(const SnapshotFile& actual, const SnapshotFile& expected) {
  EXPECT_TRUE(actual.coordinates.fileTypeMatches && actual.velocity.fileTypeMatches &&
              actual.pressure.fileTypeMatches && actual.numberDensity.fileTypeMatches && actual.kind.fileTypeMatches &&
              actual.freeSurface.fileTypeMatches && actual.connectivity.fileTypeMatches && actual.id.fileTypeMatches);
  expectIdentical(actual.coordinates, expected.coordinates, "coordinates");
  expectIdentical(actual.velocity, expected.velocity, "velocity");
  expectIdentical(actual.pressure, expected.pressure, "pressure");
  expectIdentical(actual.numberDensity, expected.numberDensity, "number_density");
  expectIdentical(actual.kind, expected.kind, "kind");
  expectIdentical(actual.freeSurface, expected.freeSurface, "free_surface");
  expectIdentical(actual.connectivity, expected.connectivity, "connectivity");
  expectIdentical(actual.id, expected.id, "id");
  EXPECT_EQ(bitsOf(actual.time), bitsOf(expected.time));
}

void expectSameFiles(const SnapshotFile& a, const SnapshotFile& b) {
  expectIdentical(a.coordinates, b.coordinates, "coordinates");
  expectIdentical(a.velocity, b.velocity, "velocity");
  expectIdentical(a.pressure, b.pressure, "pressure");
  expectIdentical(a.numberDensity, b.numberDensity, "number_density");
  expectIdentical(a.kind, b.kind, "kind");
  expectIdentical(a.freeSurface, b.freeSurface, "free_surface");
  expectIdentical(a.connectivity, b.connectivity, "connectivity");
  expectIdentical(a.id, b.id, "id");
  EXPECT_EQ(bitsOf(a.time), bitsOf(b.time));
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

//! Writes two snapshots of the state collectively, rank r holding ids bounds[r] .. bounds[r + 1] - 1
//! in an order of its own, into directory/collective; then rank 0 alone writes the whole state,
//! shuffled, through a communicator of its own (split from the world) into directory/one_rank and
//! through a Teuchos::SerialComm into directory/serial_comm; then rank 0 reads every file back.
//! Before the last collective call only ASSERTs that every rank evaluates alike: a rank returning
//! early alone would leave the others waiting.
void expectCollectiveWriteMatchesOneRank(const Teuchos::RCP<const Comm>& comm, const fs::path& directory,
                                         const std::vector<long long>& bounds) {
  const int rank = comm->getRank();
  ASSERT_EQ(bounds.size(), static_cast<std::size_t>(comm->getSize()) + 1);
  ASSERT_EQ(bounds.front(), 0);
  ASSERT_EQ(bounds.back(), stateSize);
  const fs::path collective = directory / "collective", oneRank = directory / "one_rank",
                 serialComm = directory / "serial_comm";
  {
    trimps::SnapshotWriter writer(collective.string(), comm);
    for (int s = 0; s < 2; ++s) {
      const std::vector<long long> ids = shuffledIds(bounds[rank], bounds[rank + 1], 17u * rank + s);
      writer.write(particlesWithIds(ids, s), snapshotTimes[s]);
    }
    EXPECT_EQ(writer.snapshotCount(), 2);
  }
  const Teuchos::RCP<const Comm> alone = comm->split(rank == 0 ? 0 : 1, rank);
  if (rank == 0) {
    EXPECT_EQ(alone->getSize(), 1);
    trimps::SnapshotWriter writer(oneRank.string(), alone);
    trimps::SnapshotWriter serialWriter(serialComm.string(), Teuchos::rcp(new Teuchos::SerialComm<int>()));
    for (int s = 0; s < 2; ++s) {
      const trimps::HostParticles<2> all = particlesWithIds(shuffledIds(0, stateSize, 1000u + s), s);
      writer.write(all, snapshotTimes[s]);
      serialWriter.write(all, snapshotTimes[s]);
    }
  }
  comm->barrier();
  if (rank != 0) return;

  for (int s = 0; s < 2; ++s) {
    SCOPED_TRACE("snapshot " + std::to_string(s));
    const std::string name = "snapshots/snapshot_00000" + std::to_string(s) + ".h5";
    const SnapshotFile written = readSnapshotFile((collective / name).string());
    const SnapshotFile byOneRank = readSnapshotFile((oneRank / name).string());
    const SnapshotFile bySerialComm = readSnapshotFile((serialComm / name).string());
    {
      SCOPED_TRACE("collective write against one rank's");
      expectSameFiles(written, byOneRank);
    }
    {
      SCOPED_TRACE("one rank's write against the input sorted by id");
      expectIdentical(byOneRank, expectedSnapshot(s, snapshotTimes[s]));
    }
    {
      SCOPED_TRACE("collective write against the input sorted by id");
      expectIdentical(written, expectedSnapshot(s, snapshotTimes[s]));
    }
    {
      SCOPED_TRACE("SerialComm write against one rank's");
      expectSameFiles(bySerialComm, byOneRank);
    }
    // Nothing in the file depends on the rank count (no times, no rank-dependent metadata).
    EXPECT_TRUE(readText(collective / name) == readText(oneRank / name)) << "snapshot files differ byte for byte";
  }
  EXPECT_EQ(readText(collective / "particles.xdmf"), readText(oneRank / "particles.xdmf"));
  EXPECT_FALSE(fs::exists(collective / "particles.xdmf.tmp"));
}

TEST_F(SnapshotWriterMpiTest, UnevenBlocksWriteTheSameSnapshotAsOneRank) {
  expectCollectiveWriteMatchesOneRank(comm_, directory_, unevenBounds(ranks_));
}

TEST_F(SnapshotWriterMpiTest, AnEmptyMiddleBlockWritesTheSameSnapshotAsOneRank) {
  if (ranks_ < 3) GTEST_SKIP() << "needs a rank between two others";
  expectCollectiveWriteMatchesOneRank(comm_, directory_, boundsWithEmptyRank(ranks_, 1));
}

TEST_F(SnapshotWriterMpiTest, AnEmptyBlockOnRankZeroWritesTheSameSnapshotAsOneRank) {
  // Rank 0 also writes the index: it must not need any rows of its own.
  if (ranks_ < 2) GTEST_SKIP() << "needs a second rank to hold the particles";
  expectCollectiveWriteMatchesOneRank(comm_, directory_, boundsWithEmptyRank(ranks_, 0));
}

TEST_F(SnapshotWriterMpiTest, AnEmptyLastBlockWritesTheSameSnapshotAsOneRank) {
  if (ranks_ < 2) GTEST_SKIP() << "needs a second rank to hold the particles";
  expectCollectiveWriteMatchesOneRank(comm_, directory_, boundsWithEmptyRank(ranks_, ranks_ - 1));
}

TEST_F(SnapshotWriterMpiTest, WritesASnapshotWithNoParticlesOnAnyRank) {
  trimps::SnapshotWriter writer(directory_.string(), comm_);
  writer.write(trimps::HostParticles<2>(0), 0.5);
  EXPECT_EQ(writer.snapshotCount(), 1);
  comm_->barrier();
  if (rank_ == 0) {
    const SnapshotFile s = readSnapshotFile(writer.snapshotPath(0));
    EXPECT_EQ(s.coordinates.dims, (std::vector<hsize_t>{0, 2}));
    EXPECT_EQ(s.id.dims, std::vector<hsize_t>{0});
    EXPECT_EQ(bitsOf(s.time), bitsOf(0.5));
  }
}

//! Runs call on every rank and expects it to throw Error on every rank, with the same message,
//! which must contain needle. The checks are collective, so every rank must call this.
template <class Error>
void expectThrowsOnEveryRank(const Comm& comm, const std::function<void()>& call, const std::string& needle) {
  std::string message;
  int threw = 0;
  try {
    call();
  } catch (const Error& error) {
    threw = 1;
    message = error.what();
  } catch (const std::exception& error) {
    message = std::string("another exception: ") + error.what();
  }
  int threwEverywhere = 0;
  Teuchos::reduceAll<int, int>(comm, Teuchos::REDUCE_MIN, threw, Teuchos::outArg(threwEverywhere));
  EXPECT_EQ(threw, 1) << "rank " << comm.getRank() << ": " << (message.empty() ? "no exception" : message);
  EXPECT_EQ(threwEverywhere, 1) << "some rank did not throw the expected exception";
  EXPECT_NE(message.find(needle), std::string::npos) << message;

  int length = static_cast<int>(message.size());
  Teuchos::broadcast<int, int>(comm, 0, Teuchos::outArg(length));
  std::string rootMessage = message;  // rank 0 sends its own, the others receive into it
  rootMessage.resize(static_cast<std::size_t>(length));
  if (length > 0) Teuchos::broadcast<int, char>(comm, 0, length, rootMessage.data());
  EXPECT_EQ(message, rootMessage) << "rank " << comm.getRank() << "'s message differs from rank 0's";
}

//! Rank r's block of ids firsts[r] .. lasts[r] - 1, unsorted.
trimps::HostParticles<2> blockOf(int rank, const std::vector<long long>& firsts, const std::vector<long long>& lasts) {
  return particlesWithIds(shuffledIds(firsts[rank], lasts[rank], 5u + rank), 0);
}

TEST_F(SnapshotWriterMpiTest, MisorderedBlocksThrowOnEveryRank) {
  if (ranks_ < 2) GTEST_SKIP() << "needs two ranks to misorder";
  trimps::SnapshotWriter writer(directory_.string(), comm_);
  // Rank r >= 2 holds 100 r .. 100 r + 99 in each case; ranks 0 and 1 vary.
  std::vector<long long> firsts(ranks_), lasts(ranks_);
  for (int r = 2; r < ranks_; ++r) {
    firsts[r] = 100 * r;
    lasts[r] = 100 * r + 100;
  }
  {
    SCOPED_TRACE("rank 1 holds ids smaller than rank 0's");
    firsts[0] = 100, lasts[0] = 200, firsts[1] = 0, lasts[1] = 100;
    const trimps::HostParticles<2> block = blockOf(rank_, firsts, lasts);
    expectThrowsOnEveryRank<std::invalid_argument>(
        *comm_, [&] { writer.write(block, 0.0); },
        "smallest id on rank 1, 0, is not larger than the largest "
        "id on rank 0, 199");
  }
  {
    SCOPED_TRACE("ranks 0 and 1 share an id");
    firsts[0] = 0, lasts[0] = 101, firsts[1] = 100, lasts[1] = 200;
    const trimps::HostParticles<2> block = blockOf(rank_, firsts, lasts);
    expectThrowsOnEveryRank<std::invalid_argument>(
        *comm_, [&] { writer.write(block, 0.0); }, "not ordered by global id across ranks");
  }
  if (ranks_ >= 3) {
    SCOPED_TRACE("rank 2 holds ids smaller than rank 0's, with an empty rank 1 between them");
    firsts[0] = 100, lasts[0] = 200, firsts[1] = lasts[1] = 0, firsts[2] = 0, lasts[2] = 100;
    const trimps::HostParticles<2> block = blockOf(rank_, firsts, lasts);
    expectThrowsOnEveryRank<std::invalid_argument>(
        *comm_, [&] { writer.write(block, 0.0); },
        "smallest id on rank 2, 0, is not larger than the largest "
        "id on rank 0, 199");
  }
  EXPECT_EQ(writer.snapshotCount(), 0);
  comm_->barrier();
  if (rank_ == 0) {
    EXPECT_FALSE(fs::exists(writer.snapshotPath(0))) << "nothing may be written after invalid input";
    EXPECT_FALSE(fs::exists(writer.xdmfPath()));
  }

  // The failed calls left every rank in step: a valid write still works.
  firsts[0] = 0, lasts[0] = 100, firsts[1] = 100, lasts[1] = 200;
  if (ranks_ >= 3) firsts[2] = 200, lasts[2] = 300;
  writer.write(blockOf(rank_, firsts, lasts), 0.0);
  EXPECT_EQ(writer.snapshotCount(), 1);
}

TEST_F(SnapshotWriterMpiTest, ABadTimeThrowsOnEveryRank) {
  trimps::SnapshotWriter writer(directory_.string(), comm_);
  const std::vector<long long> bounds = unevenBounds(ranks_);
  const trimps::HostParticles<2> block = particlesWithIds(shuffledIds(bounds[rank_], bounds[rank_ + 1], 3u), 0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  expectThrowsOnEveryRank<std::invalid_argument>(
      *comm_, [&] { writer.write(block, nan); }, "is not finite");
  expectThrowsOnEveryRank<std::invalid_argument>(
      *comm_, [&] { writer.write(block, -inf); }, "is not finite");
  {
    SCOPED_TRACE("a non-finite time on the last rank only");
    const double time = rank_ == ranks_ - 1 ? inf : 0.0;
    expectThrowsOnEveryRank<std::invalid_argument>(
        *comm_, [&] { writer.write(block, time); }, "is not finite");
  }
  if (ranks_ >= 2) {
    SCOPED_TRACE("rank 1's time differs");
    const double time = rank_ == 1 ? 1.0 : 0.0;
    expectThrowsOnEveryRank<std::invalid_argument>(
        *comm_, [&] { writer.write(block, time); }, "the time differs between ranks: 0 on rank 0, 1 on rank 1");
  }
  EXPECT_EQ(writer.snapshotCount(), 0);
  comm_->barrier();
  if (rank_ == 0) {
    EXPECT_FALSE(fs::exists(writer.snapshotPath(0)));
  }
  writer.write(block, 0.0);
  EXPECT_EQ(writer.snapshotCount(), 1);
}

//! HDF5's error stack is expected in these tests: keep it out of the log while in scope.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &printer_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, printer_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t printer_ = nullptr;
  void* data_ = nullptr;
};

TEST_F(SnapshotWriterMpiTest, AnHdf5FailureThrowsOnEveryRank) {
  trimps::SnapshotWriter writer(directory_.string(), comm_);
  comm_->barrier();
  if (rank_ == 0) fs::remove_all(directory_ / "snapshots");
  comm_->barrier();
  const std::vector<long long> bounds = unevenBounds(ranks_);
  const trimps::HostParticles<2> block = particlesWithIds(shuffledIds(bounds[rank_], bounds[rank_ + 1], 4u), 0);
  {
    const QuietHdf5 quiet;
    expectThrowsOnEveryRank<std::runtime_error>(
        *comm_, [&] { writer.write(block, 0.0); }, "H5Fcreate");
    expectThrowsOnEveryRank<std::runtime_error>(
        *comm_, [&] { writer.write(block, 0.0); }, writer.snapshotPath(0));
  }
  EXPECT_EQ(writer.snapshotCount(), 0);
  comm_->barrier();
  if (rank_ == 0) {
    EXPECT_FALSE(fs::exists(writer.xdmfPath()));
  }
}

TEST_F(SnapshotWriterMpiTest, ADirectoryRankZeroCannotCreateThrowsOnEveryRank) {
  const fs::path blocker = directory_ / "file";
  if (rank_ == 0) {
    fs::create_directories(directory_);
    std::ofstream(blocker) << "not a directory";
  }
  comm_->barrier();
  expectThrowsOnEveryRank<std::runtime_error>(
      *comm_, [&] { trimps::SnapshotWriter writer(blocker.string(), comm_); }, blocker.string());
}

}  // namespace
