//! \file ParticleFile.cpp
//! Particle files written collectively through parallel HDF5 (the C API over MPI-IO), and read back
//! whole on one rank.
#include "trimps/io/ParticleFile.hpp"

#include "MpiFileHelpers.hpp"
#include "RoundTripNumber.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

// Every rank writes its own rows into the one file: a serial HDF5 has no MPI-IO driver, and a
// writer that silently fell back to one rank would need all particles there.
#ifndef H5_HAVE_PARALLEL
#error "trimps::writeParticleFile needs a parallel (MPI) build of HDF5, e.g. Debian's libhdf5-openmpi-dev"
#endif

namespace trimps {

namespace {

using detail::broadcastFrom;
using detail::rawCommunicator;
namespace fs = std::filesystem;

//! The innermost entry of HDF5's error stack, which names the cause (a write that reached the file
//! system gives its errno text: "No space left on device"); empty when the stack is empty. Clears
//! the stack. Its automatic printing is off (writeParticleFile), so this is the one report of it.
std::string innermostHdf5Error() {
  std::string message;
  const H5E_walk2_t innermost = [](unsigned n, const H5E_error2_t* error, void* data) -> herr_t {
    if (n == 0 && error->desc != nullptr) *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &message);
  H5Eclear2(H5E_DEFAULT);
  // The POSIX driver's text lists every offset and size of the write; its reason is what matters.
  constexpr std::size_t longest = 300;
  if (message.size() > longest) message = message.substr(0, longest) + "...";
  return message;
}

//! HDF5 prints its whole error stack (dozens of lines a failure) unless told not to; the failures
//! are reported by the exceptions thrown here, with the stack's innermost cause.
void silenceHdf5ErrorStack() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

//! The file being written and the ranks writing it.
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
    const std::string cause = succeeded ? std::string() : innermostHdf5Error();
    const int mine = succeeded ? size : rank;
    int lowestFailing = size;
    MPI_Allreduce(&mine, &lowestFailing, 1, MPI_INT, MPI_MIN, comm);
    if (lowestFailing == size) return;
    // The cause as the failing rank saw it, on every rank, so that all throw the same message.
    const std::string reason = broadcastFrom(comm, lowestFailing, cause);
    const std::string where = size > 1 ? " on rank " + std::to_string(lowestFailing) : std::string();
    throw std::runtime_error("trimps::writeParticleFile: " + call + " failed" + where + " for '" + path + "'" +
                             (reason.empty() ? std::string() : ": " + reason));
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
template <int Dim>
std::vector<int> orderByGlobalId(const HostParticles<Dim>& particles) {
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
template <int Dim>
RowBlock checkAndPlaceBlocks(const HostParticles<Dim>& block, const std::vector<int>& order, double time,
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
    throw std::invalid_argument("trimps::writeParticleFile: " + what + " ('" + collective.path + "')");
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

//! Creates the file with untimed objects and MPI-IO access, for collective writes.
Hdf5Handle createFile(const Collective& collective) {
  // The root group's creation properties come from the file creation list: untimed as well.
  Hdf5Handle creation(H5Pcreate(H5P_FILE_CREATE), H5Pclose, collective, "H5Pcreate(H5P_FILE_CREATE)");
  checkStatus(H5Pset_obj_track_times(creation.get(), false), collective, "H5Pset_obj_track_times (file)");
  Hdf5Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, collective, "H5Pcreate(H5P_FILE_ACCESS)");
  checkStatus(H5Pset_fapl_mpio(access.get(), collective.comm, MPI_INFO_NULL), collective, "H5Pset_fapl_mpio");
  return Hdf5Handle(H5Fcreate(collective.path.c_str(), H5F_ACC_TRUNC, creation.get(), access.get()), H5Fclose,
                    collective, "H5Fcreate");
}

//! Reads the whole dataset name into values; its element count must be expected.
template <class Value>
void readDataset(hid_t file, const std::string& path, const char* name, hid_t memoryType, std::vector<Value>& values,
                 std::size_t expected) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error("trimps::readParticleFile: " + what + " (dataset /" + name + " of '" + path + "')");
  };
  const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
  if (dataset < 0) fail("cannot open the dataset");
  const hid_t space = H5Dget_space(dataset);
  const hssize_t count = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
  if (space >= 0) H5Sclose(space);
  if (count < 0 || static_cast<std::size_t>(count) != expected) {
    H5Dclose(dataset);
    fail("expected " + std::to_string(expected) + " values, found " + std::to_string(count));
  }
  values.resize(expected);
  const herr_t status = expected == 0 ? 0 : H5Dread(dataset, memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(dataset);
  if (status < 0) fail("H5Dread failed");
}

//! The element count of a 1-D dataset, -1 when the file has no such dataset.
long long datasetSize(hid_t file, const char* name) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return -1;
  const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
  if (dataset < 0) return -1;
  const hid_t space = H5Dget_space(dataset);
  const long long count = space >= 0 ? static_cast<long long>(H5Sget_simple_extent_npoints(space)) : -1;
  if (space >= 0) H5Sclose(space);
  H5Dclose(dataset);
  return count;
}

}  // namespace

template <int Dim>
long long writeParticleFile(const std::string& path, const HostParticles<Dim>& block, double time,
                            const Teuchos::RCP<const Teuchos::Comm<int>>& comm, const ParticleFileExtras& extras) {
  silenceHdf5ErrorStack();
  const Collective collective{rawCommunicator(comm), comm->getRank(), comm->getSize(), path};
  const std::vector<int> order = orderByGlobalId(block);
  const RowBlock rows = checkAndPlaceBlocks(block, order, time, collective);
  if (extras.owner && extras.owner->size() != order.size()) {
    throw std::invalid_argument("trimps::writeParticleFile: " + std::to_string(extras.owner->size()) +
                                " owners for a block of " + std::to_string(order.size()) + " particles");
  }

  std::vector<double> coordinates(Dim * order.size()), velocity(Dim * order.size()), pressure(order.size()),
      numberDensity(order.size());
  std::vector<int> kind(order.size()), freeSurface(order.size()), owner;
  std::vector<long long> id(order.size());
  // Global rows: the connectivity numbers the vertices of the whole file, not of this block.
  std::vector<int> connectivity(order.size());
  std::iota(connectivity.begin(), connectivity.end(), static_cast<int>(rows.offset));
  if (extras.owner) owner.resize(order.size());
  for (std::size_t row = 0; row < order.size(); ++row) {
    const int i = order[row];
    // Indexed through the views, not their data pointers, so any view layout works.
    for (int d = 0; d < Dim; ++d) {
      coordinates[Dim * row + d] = block.position(i, d);
      velocity[Dim * row + d] = block.velocity(i, d);
    }
    pressure[row] = block.pressure(i);
    numberDensity[row] = block.numberDensity(i);
    kind[row] = block.kind(i);
    freeSurface[row] = block.freeSurface(i);
    id[row] = block.globalId(i);
    if (extras.owner) owner[row] = (*extras.owner)[static_cast<std::size_t>(i)];
  }

  bool created = false;  // the file exists, truncated: a failure from then on leaves a partial file
  try {
    Hdf5Handle file = createFile(collective);
    created = true;
    {
      // Collective transfers let MPI-IO merge the ranks' rows into few large writes.
      Hdf5Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, collective, "H5Pcreate(H5P_DATASET_XFER)");
      checkStatus(H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE), collective, "H5Pset_dxpl_mpio");
      const Hdf5Handle datasetCreation = datasetCreationProperties(collective);
      const hid_t fileId = file.get(), untimed = datasetCreation.get(), collectiveTransfer = transfer.get();
      const auto dataset = [&](const char* name, hid_t fileType, hid_t memoryType, const auto& values, hsize_t columns,
                               const RowBlock& where) {
        writeDataset(fileId, untimed, collectiveTransfer, collective, name, fileType, memoryType, values, where,
                     columns);
      };
      dataset("coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, coordinates, Dim, rows);
      dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, velocity, Dim, rows);
      dataset("pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, pressure, 1, rows);
      dataset("number_density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, numberDensity, 1, rows);
      dataset("kind", H5T_STD_I32LE, H5T_NATIVE_INT, kind, 1, rows);
      dataset("free_surface", H5T_STD_I32LE, H5T_NATIVE_INT, freeSurface, 1, rows);
      dataset("id", H5T_STD_I64LE, H5T_NATIVE_LLONG, id, 1, rows);
      // One vertex cell per particle, for the XDMF topology: without explicit connectivity the Xdmf3
      // readers make no cells, and ParaView then draws nothing.
      dataset("connectivity", H5T_STD_I32LE, H5T_NATIVE_INT, connectivity, 1, rows);
      if (extras.owner) dataset("owner", H5T_STD_I32LE, H5T_NATIVE_INT, owner, 1, rows);
      for (const auto& [name, text] : extras.texts) {
        // Rank 0 writes the bytes; the others take part in the collective calls with no rows.
        std::vector<unsigned char> bytes;
        if (collective.rank == 0) bytes.assign(text.begin(), text.end());
        RowBlock whole;
        whole.total = text.size();
        whole.count = collective.rank == 0 ? text.size() : 0;
        dataset(name.c_str(), H5T_STD_U8LE, H5T_NATIVE_UCHAR, bytes, 1, whole);
      }
      writeTimeAttribute(fileId, collective, time);
    }
    file.close(collective, "H5Fclose");
  } catch (...) {
    if (!created) throw;
    // A partial file would read as complete (a full disk cuts it anywhere). The handles are closed
    // by now, on every rank alike: the failure was agreed collectively.
    std::error_code ignored;
    if (collective.rank == 0) fs::remove(collective.path, ignored);
    try {
      throw;
    } catch (const std::runtime_error& error) {
      // MPI-IO reports a failed write without its errno: the free space tells a full disk.
      const fs::space_info space = fs::space(fs::path(collective.path).parent_path(), ignored);
      if (ignored) throw;
      throw std::runtime_error(std::string(error.what()) + " (" + std::to_string(space.available) +
                               " bytes free on its file system)");
    }
  }
  return static_cast<long long>(rows.total);
}

template <int Dim>
ParticleFileContents<Dim> readParticleFile(const std::string& path, const std::vector<std::string>& textNames) {
  silenceHdf5ErrorStack();
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("trimps::readParticleFile: cannot open '" + path + "'");
  ParticleFileContents<Dim> contents;
  try {
    const long long n = datasetSize(file, "id");
    if (n < 0 || n > INT_MAX) throw std::runtime_error("trimps::readParticleFile: no valid /id in '" + path + "'");
    const std::size_t count = static_cast<std::size_t>(n);
    std::vector<double> coordinates, velocity, pressure, numberDensity;
    std::vector<int> kind, freeSurface;
    std::vector<long long> id;
    readDataset(file, path, "coordinates", H5T_NATIVE_DOUBLE, coordinates, Dim * count);
    readDataset(file, path, "velocity", H5T_NATIVE_DOUBLE, velocity, Dim * count);
    readDataset(file, path, "pressure", H5T_NATIVE_DOUBLE, pressure, count);
    readDataset(file, path, "number_density", H5T_NATIVE_DOUBLE, numberDensity, count);
    readDataset(file, path, "kind", H5T_NATIVE_INT, kind, count);
    readDataset(file, path, "free_surface", H5T_NATIVE_INT, freeSurface, count);
    readDataset(file, path, "id", H5T_NATIVE_LLONG, id, count);
    if (datasetSize(file, "owner") >= 0) readDataset(file, path, "owner", H5T_NATIVE_INT, contents.owner, count);
    for (const auto& name : textNames) {
      const long long size = datasetSize(file, name.c_str());
      if (size < 0) continue;
      std::vector<unsigned char> bytes;
      readDataset(file, path, name.c_str(), H5T_NATIVE_UCHAR, bytes, static_cast<std::size_t>(size));
      contents.texts[name] = std::string(bytes.begin(), bytes.end());
    }
    const hid_t attribute = H5Aopen(file, "time", H5P_DEFAULT);
    const herr_t status = attribute >= 0 ? H5Aread(attribute, H5T_NATIVE_DOUBLE, &contents.time) : -1;
    if (attribute >= 0) H5Aclose(attribute);
    if (status < 0) throw std::runtime_error("trimps::readParticleFile: cannot read the time of '" + path + "'");

    HostParticles<Dim>& p = contents.particles;
    p = HostParticles<Dim>(static_cast<int>(count));
    for (std::size_t i = 0; i < count; ++i) {
      for (int d = 0; d < Dim; ++d) {
        p.position(i, d) = coordinates[Dim * i + d];
        p.velocity(i, d) = velocity[Dim * i + d];
      }
      p.pressure(i) = pressure[i];
      p.numberDensity(i) = numberDensity[i];
      p.kind(i) = kind[i];
      p.freeSurface(i) = freeSurface[i];
      p.globalId(i) = id[i];
    }
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  H5Fclose(file);
  return contents;
}

int particleFileDimension(const std::string& path) {
  silenceHdf5ErrorStack();
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("trimps::particleFileDimension: cannot open '" + path + "'");
  hsize_t extent[2] = {0, 0};
  int rank = -1;
  const hid_t dataset =
      H5Lexists(file, "coordinates", H5P_DEFAULT) > 0 ? H5Dopen2(file, "coordinates", H5P_DEFAULT) : -1;
  if (dataset >= 0) {
    const hid_t space = H5Dget_space(dataset);
    if (space >= 0) {
      rank = H5Sget_simple_extent_ndims(space);
      if (rank == 2) H5Sget_simple_extent_dims(space, extent, nullptr);
      H5Sclose(space);
    }
    H5Dclose(dataset);
  }
  H5Fclose(file);
  if (rank != 2 || (extent[1] != 2 && extent[1] != 3)) {
    throw std::runtime_error("trimps::particleFileDimension: no N x 2 or N x 3 /coordinates in '" + path + "'");
  }
  return static_cast<int>(extent[1]);
}

template long long writeParticleFile(const std::string&, const HostParticles<2>&, double,
                                     const Teuchos::RCP<const Teuchos::Comm<int>>&, const ParticleFileExtras&);
template long long writeParticleFile(const std::string&, const HostParticles<3>&, double,
                                     const Teuchos::RCP<const Teuchos::Comm<int>>&, const ParticleFileExtras&);
template ParticleFileContents<2> readParticleFile(const std::string&, const std::vector<std::string>&);
template ParticleFileContents<3> readParticleFile(const std::string&, const std::vector<std::string>&);

}  // namespace trimps
