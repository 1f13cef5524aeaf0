//! \file SnapshotWriter.cpp
//! HDF5 snapshots written collectively through parallel HDF5 (the C API over MPI-IO), and the XDMF
//! index that ties them into a time series.
#include "trimps/io/SnapshotWriter.hpp"

#include "RoundTripNumber.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_DefaultSerialComm.hpp>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

// Every rank writes its own rows into the one file: a serial HDF5 has no MPI-IO driver, and a
// writer that silently fell back to one rank would need all particles there.
#ifndef H5_HAVE_PARALLEL
#error "trimps::SnapshotWriter needs a parallel (MPI) build of HDF5, e.g. Debian's libhdf5-openmpi-dev"
#endif

namespace trimps {

namespace {

namespace fs = std::filesystem;

//! The raw communicator under a Teuchos one, for MPI-IO and for the writer's own collectives.
MPI_Comm rawCommunicator(const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  if (comm.is_null()) throw std::invalid_argument("trimps::SnapshotWriter: null communicator");
  if (const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(comm.get())) return (*mpi->getRawMpiComm())();
  // A serial comm is one rank on its own: MPI-IO then writes through MPI_COMM_SELF.
  if (dynamic_cast<const Teuchos::SerialComm<int>*>(comm.get()) != nullptr) return MPI_COMM_SELF;
  throw std::invalid_argument(
      "trimps::SnapshotWriter: the communicator is neither a Teuchos::MpiComm nor a Teuchos::SerialComm");
}

//! Rank 0's failure message (empty: it succeeded) on every rank, so that all throw the same error
//! or none, and none goes on alone into the next collective call.
std::string broadcastFromRoot(MPI_Comm comm, std::string message) {
  unsigned long long length = message.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  message.resize(static_cast<std::size_t>(length));
  if (length > 0) MPI_Bcast(message.data(), static_cast<int>(length), MPI_CHAR, 0, comm);
  return message;
}

//! The snapshot file being written and the ranks writing it.
struct Collective {
  MPI_Comm comm;
  int rank;
  int size;
  std::string path;

  //! Every rank reports whether its part of call succeeded; if any failed, all throw the same
  //! std::runtime_error, naming the lowest failing rank. A rank that threw alone would leave the
  //! others waiting in the next collective HDF5 call. One small all-reduce per call: a snapshot
  //! makes a few dozen, noise next to the writing itself.
  void agree(bool succeeded, const std::string& call) const {
    const int mine = succeeded ? size : rank;
    int lowestFailing = size;
    MPI_Allreduce(&mine, &lowestFailing, 1, MPI_INT, MPI_MIN, comm);
    if (lowestFailing == size) return;
    const std::string where = size > 1 ? " on rank " + std::to_string(lowestFailing) : std::string();
    throw std::runtime_error("trimps::SnapshotWriter: " + call + " failed" + where + " for '" + path + "'");
  }
};

//! Owns one HDF5 identifier, so that every exit path, including a throw, releases it. The throws are
//! collective (Collective::agree), so every rank unwinds the same handles in the same order, which
//! the collective closes of parallel HDF5 need.
class Hdf5Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Hdf5Handle(hid_t id, Closer closer, const Collective& collective, const std::string& call)
      : id_(id), closer_(closer) {
    try {
      collective.agree(id_ >= 0, call);
    } catch (...) {
      // Another rank failed: this rank's identifier is valid but no destructor will release it.
      if (id_ >= 0) closer_(id_);
      throw;
    }
  }
  ~Hdf5Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Hdf5Handle(Hdf5Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(Hdf5Handle&&) = delete;

  hid_t get() const { return id_; }

  //! Closes now and reports failure; for the file, whose close is where buffered data reach disk.
  void close(const Collective& collective, const std::string& call) {
    const herr_t status = closer_(id_);
    id_ = -1;
    collective.agree(status >= 0, call);
  }

 private:
  hid_t id_;
  Closer closer_;
};

void checkStatus(herr_t status, const Collective& collective, const std::string& call) {
  collective.agree(status >= 0, call);
}

//! Dataset creation properties without modification times, which would make two writes of the
//! same particles differ, and without fill values: every row is written, so filling would only
//! write the dataset twice.
Hdf5Handle datasetCreationProperties(const Collective& collective) {
  Hdf5Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, collective, "H5Pcreate(H5P_DATASET_CREATE)");
  checkStatus(H5Pset_obj_track_times(properties.get(), false), collective, "H5Pset_obj_track_times (dataset)");
  checkStatus(H5Pset_fill_time(properties.get(), H5D_FILL_TIME_NEVER), collective, "H5Pset_fill_time");
  return properties;
}

//! Where this rank's rows go in every dataset: rows offset .. offset + count - 1 of total.
struct RowBlock {
  hsize_t offset = 0;
  hsize_t count = 0;
  hsize_t total = 0;
};

//! Creates one row-major dataset of rows.total x columns values (columns == 1: a 1-D dataset), and
//! writes this rank's rows into it in one collective call.
template <class Value>
void writeDataset(hid_t file, hid_t creation, hid_t transfer, const Collective& collective, const char* name,
                  hid_t fileType, hid_t memoryType, const std::vector<Value>& values, const RowBlock& rows,
                  hsize_t columns) {
  const std::string dataset = name;
  const int rank = columns == 1 ? 1 : 2;
  const hsize_t dims[2] = {rows.total, columns};
  Hdf5Handle fileSpace(H5Screate_simple(rank, dims, nullptr), H5Sclose, collective, "H5Screate_simple " + dataset);
  Hdf5Handle created(H5Dcreate2(file, name, fileType, fileSpace.get(), H5P_DEFAULT, creation, H5P_DEFAULT), H5Dclose,
                     collective, "H5Dcreate2 " + dataset);
  // rows.total is the same on every rank, so either all ranks write or none does.
  if (rows.total == 0) return;
  const hsize_t start[2] = {rows.offset, 0}, count[2] = {rows.count, columns};
  // An empty block selects nothing, but its rank still takes part in the collective write.
  const herr_t selected = rows.count == 0
                              ? H5Sselect_none(fileSpace.get())
                              : H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  checkStatus(selected, collective, "H5Sselect_hyperslab " + dataset);
  Hdf5Handle memorySpace(H5Screate_simple(rank, count, nullptr), H5Sclose, collective,
                         "H5Screate_simple (memory) " + dataset);
  // HDF5 rejects a null buffer even where this rank writes nothing, and an empty vector may have one.
  const Value nothing{};
  const void* buffer = values.empty() ? static_cast<const void*>(&nothing) : values.data();
  checkStatus(H5Dwrite(created.get(), memoryType, memorySpace.get(), fileSpace.get(), transfer, buffer), collective,
              "H5Dwrite " + dataset);
}

//! Every rank writes the same value: attributes are file metadata, which parallel HDF5 requires to
//! be identical across ranks.
void writeTimeAttribute(hid_t file, const Collective& collective, double time) {
  Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose, collective, "H5Screate(H5S_SCALAR)");
  Hdf5Handle attribute(H5Acreate2(file, "time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                       collective, "H5Acreate2 time");
  checkStatus(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &time), collective, "H5Awrite time");
}

//! Row order of a block: by global id, ties (which a valid set never has) by input position.
std::vector<int> orderByGlobalId(const HostParticles& particles) {
  std::vector<int> order(static_cast<std::size_t>(particles.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return particles.globalId(a) < particles.globalId(b); });
  return order;
}

long long bitsOf(double value) {
  long long bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

double doubleOf(long long bits) {
  double value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

//! Checks the input of every rank and places this rank's rows. One all-gather of each block's
//! size, smallest and largest id and the time gives every rank the whole picture, so all reach
//! the same verdict (and throw the same std::invalid_argument) before any file is touched, and
//! the row offsets (the exclusive prefix sum of the sizes) and the total follow from it without
//! a further message. order: the block's rows by increasing global id.
RowBlock checkAndPlaceBlocks(const HostParticles& block, const std::vector<int>& order, double time,
                             const Collective& collective) {
  constexpr int fields = 4;
  const long long size = static_cast<long long>(order.size());
  const long long mine[fields] = {size, size > 0 ? block.globalId(order.front()) : 0,
                                  size > 0 ? block.globalId(order.back()) : 0, bitsOf(time)};
  std::vector<long long> all(static_cast<std::size_t>(fields) * static_cast<std::size_t>(collective.size));
  MPI_Allgather(mine, fields, MPI_LONG_LONG, all.data(), fields, MPI_LONG_LONG, collective.comm);
  const auto sizeOn = [&](int r) { return all[fields * r]; };
  const auto smallestIdOn = [&](int r) { return all[fields * r + 1]; };
  const auto largestIdOn = [&](int r) { return all[fields * r + 2]; };
  const auto timeBitsOn = [&](int r) { return all[fields * r + 3]; };
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("trimps::SnapshotWriter: " + what + " ('" + collective.path + "')");
  };
  const auto rankText = [&](int r) { return collective.size > 1 ? " on rank " + std::to_string(r) : std::string(); };

  for (int r = 0; r < collective.size; ++r) {
    if (!std::isfinite(doubleOf(timeBitsOn(r)))) {
      fail("time " + roundTripText(doubleOf(timeBitsOn(r))) + " is not finite" + rankText(r));
    }
  }
  // Bit for bit: the attribute is written by every rank and must be one value.
  for (int r = 1; r < collective.size; ++r) {
    if (timeBitsOn(r) != timeBitsOn(0)) {
      fail("the time differs between ranks: " + roundTripText(doubleOf(timeBitsOn(0))) + " on rank 0, " +
           roundTripText(doubleOf(timeBitsOn(r))) + " on rank " + std::to_string(r));
    }
  }
  // Each non-empty block against the last non-empty one before it: that is the neighbour whose rows
  // it follows in the file.
  int previous = -1;
  for (int r = 0; r < collective.size; ++r) {
    if (sizeOn(r) == 0) continue;
    if (previous >= 0 && smallestIdOn(r) <= largestIdOn(previous)) {
      fail("the blocks are not ordered by global id across ranks: the smallest id on rank " + std::to_string(r) + ", " +
           std::to_string(smallestIdOn(r)) + ", is not larger than the largest id on rank " + std::to_string(previous) +
           ", " + std::to_string(largestIdOn(previous)));
    }
    previous = r;
  }

  RowBlock rows;
  long long total = 0;
  for (int r = 0; r < collective.size; ++r) {
    if (r == collective.rank) rows.offset = static_cast<hsize_t>(total);
    total += sizeOn(r);
  }
  if (total > INT_MAX) {
    fail(std::to_string(total) + " particles are more than the int32 connectivity can number");
  }
  rows.count = static_cast<hsize_t>(size);
  rows.total = static_cast<hsize_t>(total);
  return rows;
}

std::string snapshotFileName(int index) {
  char name[64];
  std::snprintf(name, sizeof(name), "snapshot_%06d.h5", index);
  return name;
}

//! One XDMF DataItem naming a dataset of a snapshot file.
void appendDataItem(std::ostringstream& xml, const std::string& indentation, const std::string& dimensions,
                    const char* numberType, int precision, const std::string& file, const char* dataset) {
  xml << indentation << "<DataItem Dimensions=\"" << dimensions << "\" NumberType=\"" << numberType << "\" Precision=\""
      << precision << "\" Format=\"HDF\">" << file << ":/" << dataset << "</DataItem>\n";
}

void appendAttribute(std::ostringstream& xml, const char* name, const char* attributeType,
                     const std::string& dimensions, const char* numberType, int precision, const std::string& file,
                     const char* dataset) {
  xml << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << attributeType << "\" Center=\"Node\">\n";
  appendDataItem(xml, "          ", dimensions, numberType, precision, file, dataset);
  xml << "        </Attribute>\n";
}

//! The XDMF <Grid> of one snapshot. file: the snapshot's path relative to the index, so that the
//! run directory can be moved.
std::string gridElement(const std::string& file, double time, long long particleCount) {
  const std::string n = std::to_string(particleCount);
  const std::string n2 = n + " 2";
  std::ostringstream xml;
  xml << "      <Grid Name=\"" << fs::path(file).stem().string() << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << roundTripText(time) << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n";
  appendDataItem(xml, "          ", n, "Int", 4, file, "connectivity");
  xml << "        </Topology>\n"
      << "        <Geometry GeometryType=\"XY\">\n";
  appendDataItem(xml, "          ", n2, "Float", 8, file, "coordinates");
  xml << "        </Geometry>\n";
  appendAttribute(xml, "pressure", "Scalar", n, "Float", 8, file, "pressure");
  // Two components, as stored: ParaView 5.11's Xdmf3 readers (the default for .xdmf) read it as a
  // 2-component array, its XDMF (Xdmf2) reader pads it to 3 components with a zero z. A 3-component
  // XDMF Function (JOIN) would suit glyphs, but the Xdmf3 readers drop such an attribute.
  appendAttribute(xml, "velocity", "Vector", n2, "Float", 8, file, "velocity");
  appendAttribute(xml, "number_density", "Scalar", n, "Float", 8, file, "number_density");
  appendAttribute(xml, "kind", "Scalar", n, "Int", 4, file, "kind");
  appendAttribute(xml, "free_surface", "Scalar", n, "Int", 4, file, "free_surface");
  appendAttribute(xml, "id", "Scalar", n, "Int", 8, file, "id");
  xml << "      </Grid>\n";
  return xml.str();
}

//! Writes the index through a temporary file and a rename, so that the index on disk always names
//! only complete snapshots. Rank 0 only.
void writeIndexFile(const std::string& xdmfPath, const std::string& gridElements) {
  const std::string xml =
      "<?xml version=\"1.0\" ?>\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" +
      gridElements +
      "    </Grid>\n"
      "  </Domain>\n"
      "</Xdmf>\n";
  const std::string temporaryPath = xdmfPath + ".tmp";
  {
    std::ofstream out(temporaryPath, std::ios::binary | std::ios::trunc);
    out << xml;
    out.close();
    if (!out) {
      throw std::runtime_error("trimps::SnapshotWriter: cannot write '" + temporaryPath + "'");
    }
  }
  std::error_code error;
  fs::rename(temporaryPath, xdmfPath, error);
  if (error) {
    const std::string reason = error.message();
    fs::remove(temporaryPath, error);
    throw std::runtime_error("trimps::SnapshotWriter: cannot rename '" + temporaryPath + "' to '" + xdmfPath +
                             "': " + reason);
  }
}

}  // namespace

SnapshotWriter::SnapshotWriter(const std::string& directory, Teuchos::RCP<const Teuchos::Comm<int>> comm,
                               SnapshotNames names)
    : comm_(std::move(comm)),
      directory_(directory),
      names_(std::move(names)),
      xdmfPath_((fs::path(directory) / names_.index).string()) {
  if (!names_.snapshot) names_.snapshot = [](int index) { return "snapshots/" + snapshotFileName(index); };
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) throw std::logic_error("trimps::SnapshotWriter: MPI is not initialised");
  const MPI_Comm raw = rawCommunicator(comm_);

  // Rank 0 alone touches the file system: on a shared file system concurrent creates of one
  // directory race, and the other ranks need only know that it exists before they write into it.
  std::string failure;
  if (comm_->getRank() == 0) {
    const fs::path snapshotDirectory = (fs::path(directory) / names_.snapshot(0)).parent_path();
    std::error_code error;
    fs::create_directories(snapshotDirectory, error);
    if (error || !fs::is_directory(snapshotDirectory)) {
      failure = "trimps::SnapshotWriter: cannot create directory '" + snapshotDirectory.string() + "'" +
                (error ? ": " + error.message() : std::string());
    }
  }
  failure = broadcastFromRoot(raw, failure);
  if (!failure.empty()) throw std::runtime_error(failure);
}

int SnapshotWriter::snapshotCount() const { return snapshotCount_; }

const std::string& SnapshotWriter::xdmfPath() const { return xdmfPath_; }

std::string SnapshotWriter::snapshotPath(int index) const {
  return (fs::path(directory_) / names_.snapshot(index)).string();
}

void SnapshotWriter::write(const HostParticles& block, double time) {
  const int index = snapshotCount();
  const Collective collective{rawCommunicator(comm_), comm_->getRank(), comm_->getSize(), snapshotPath(index)};
  const std::vector<int> order = orderByGlobalId(block);
  const RowBlock rows = checkAndPlaceBlocks(block, order, time, collective);

  std::vector<double> coordinates(2 * order.size()), velocity(2 * order.size()), pressure(order.size()),
      numberDensity(order.size());
  std::vector<int> kind(order.size()), freeSurface(order.size());
  std::vector<long long> id(order.size());
  // Global rows: the connectivity numbers the vertices of the whole file, not of this block.
  std::vector<int> connectivity(order.size());
  std::iota(connectivity.begin(), connectivity.end(), static_cast<int>(rows.offset));
  for (std::size_t row = 0; row < order.size(); ++row) {
    const int i = order[row];
    // Indexed through the views, not their data pointers, so any view layout works.
    coordinates[2 * row] = block.position(i, 0);
    coordinates[2 * row + 1] = block.position(i, 1);
    velocity[2 * row] = block.velocity(i, 0);
    velocity[2 * row + 1] = block.velocity(i, 1);
    pressure[row] = block.pressure(i);
    numberDensity[row] = block.numberDensity(i);
    kind[row] = block.kind(i);
    freeSurface[row] = block.freeSurface(i);
    id[row] = block.globalId(i);
  }

  {
    // The root group's creation properties come from the file creation list: untimed as well.
    Hdf5Handle creation(H5Pcreate(H5P_FILE_CREATE), H5Pclose, collective, "H5Pcreate(H5P_FILE_CREATE)");
    checkStatus(H5Pset_obj_track_times(creation.get(), false), collective, "H5Pset_obj_track_times (file)");
    Hdf5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, collective, "H5Pcreate(H5P_FILE_ACCESS)");
    checkStatus(H5Pset_fapl_mpio(access.get(), collective.comm, MPI_INFO_NULL), collective, "H5Pset_fapl_mpio");
    // Collective transfers let MPI-IO merge the ranks' rows into few large writes.
    Hdf5Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, collective, "H5Pcreate(H5P_DATASET_XFER)");
    checkStatus(H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE), collective, "H5Pset_dxpl_mpio");
    Hdf5Handle file(H5Fcreate(collective.path.c_str(), H5F_ACC_TRUNC, creation.get(), access.get()), H5Fclose,
                    collective, "H5Fcreate");
    {
      const Hdf5Handle datasetCreation = datasetCreationProperties(collective);
      const hid_t fileId = file.get(), untimed = datasetCreation.get(), collectiveTransfer = transfer.get();
      const auto dataset = [&](const char* name, hid_t fileType, hid_t memoryType, const auto& values,
                               hsize_t columns) {
        writeDataset(fileId, untimed, collectiveTransfer, collective, name, fileType, memoryType, values, rows,
                     columns);
      };
      dataset("coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, coordinates, 2);
      dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, velocity, 2);
      dataset("pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, pressure, 1);
      dataset("number_density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, numberDensity, 1);
      dataset("kind", H5T_STD_I32LE, H5T_NATIVE_INT, kind, 1);
      dataset("free_surface", H5T_STD_I32LE, H5T_NATIVE_INT, freeSurface, 1);
      dataset("id", H5T_STD_I64LE, H5T_NATIVE_LLONG, id, 1);
      // One vertex cell per particle, for the XDMF topology: without explicit connectivity the Xdmf3
      // readers make no cells, and ParaView then draws nothing.
      dataset("connectivity", H5T_STD_I32LE, H5T_NATIVE_INT, connectivity, 1);
      writeTimeAttribute(fileId, collective, time);
    }
    file.close(collective, "H5Fclose");
  }

  if (collective.rank == 0) {
    gridElements_ += gridElement(names_.snapshot(index), time, static_cast<long long>(rows.total));
  }
  ++snapshotCount_;
  writeIndex();
}

void SnapshotWriter::writeIndex() const {
  std::string failure;
  if (comm_->getRank() == 0) {
    try {
      writeIndexFile(xdmfPath_, gridElements_);
    } catch (const std::exception& error) {
      failure = error.what();
    }
  }
  failure = broadcastFromRoot(rawCommunicator(comm_), failure);
  if (!failure.empty()) throw std::runtime_error(failure);
}

}  // namespace trimps
