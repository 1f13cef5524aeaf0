//! \file SnapshotWriter.cpp
//! The numbering of the snapshot files and the XDMF index that ties them into a time series; the
//! files themselves are written by writeParticleFile.
#include "trimps/io/SnapshotWriter.hpp"

#include "MpiFileHelpers.hpp"
#include "RoundTripNumber.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "trimps/io/ParticleFile.hpp"

namespace trimps {

namespace {

namespace fs = std::filesystem;
using detail::broadcastFromRoot;
using detail::rawCommunicator;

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

//! The XDMF <Grid> of one snapshot of dimension 2 (geometry XY) or 3 (XYZ). file: the snapshot's
//! path relative to the index, so that the run directory can be moved.
std::string gridElement(const std::string& file, double time, long long particleCount, int dimension) {
  const std::string n = std::to_string(particleCount);
  const std::string n2 = n + " " + std::to_string(dimension);
  std::ostringstream xml;
  xml << "      <Grid Name=\"" << fs::path(file).stem().string() << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << roundTripText(time) << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">\n";
  appendDataItem(xml, "          ", n, "Int", 4, file, "connectivity");
  xml << "        </Topology>\n"
      << "        <Geometry GeometryType=\"" << (dimension == 3 ? "XYZ" : "XY") << "\">\n";
  appendDataItem(xml, "          ", n2, "Float", 8, file, "coordinates");
  xml << "        </Geometry>\n";
  appendAttribute(xml, "pressure", "Scalar", n, "Float", 8, file, "pressure");
  // Dim components, as stored. In 2D, ParaView 5.11's Xdmf3 readers (the default for .xdmf) read
  // it as a 2-component array, its XDMF (Xdmf2) reader pads it to 3 components with a zero z. A
  // 3-component XDMF Function (JOIN) would suit glyphs, but the Xdmf3 readers drop such an attribute.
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
      std::error_code ignored;
      fs::remove(temporaryPath, ignored);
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

SnapshotWriter::SnapshotWriter(const std::string& directory, Teuchos::RCP<const Teuchos::Comm<int>> comm,
                               const SnapshotSeries& resume)
    : SnapshotWriter(directory, std::move(comm)) {
  snapshotCount_ = resume.count;
  // The index is rank 0's; a snapshot numbered past the series was written after it (a run that
  // went on past its checkpoint) and goes, so that snapshots/*.h5 holds one run's files only.
  std::string failure;
  if (comm_->getRank() == 0) {
    gridElements_ = resume.gridElements;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(fs::path(directory_) / "snapshots", error)) {
      const std::string name = entry.path().filename().string();
      int number = -1;
      if (std::sscanf(name.c_str(), "snapshot_%d.h5", &number) == 1 && number >= resume.count &&
          name == snapshotFileName(number)) {
        fs::remove(entry.path(), error);
        if (error)
          failure = "trimps::SnapshotWriter: cannot remove '" + entry.path().string() + "': " + error.message();
      }
    }
    if (error && failure.empty()) failure = "trimps::SnapshotWriter: cannot list '" + directory_ + "/snapshots'";
  }
  failure = broadcastFromRoot(rawCommunicator(comm_), failure);
  if (!failure.empty()) throw std::runtime_error(failure);
  writeIndex();
}

int SnapshotWriter::snapshotCount() const { return snapshotCount_; }

const std::string& SnapshotWriter::xdmfPath() const { return xdmfPath_; }

std::string SnapshotWriter::snapshotPath(int index) const {
  return (fs::path(directory_) / names_.snapshot(index)).string();
}

template <int Dim>
void SnapshotWriter::write(const HostParticles<Dim>& block, double time) {
  const int index = snapshotCount();
  const long long rows = writeParticleFile(snapshotPath(index), block, time, comm_);
  if (comm_->getRank() == 0) {
    gridElements_ += gridElement(names_.snapshot(index), time, rows, Dim);
  }
  ++snapshotCount_;
  writeIndex();
}

SnapshotSeries SnapshotWriter::series() const { return SnapshotSeries{snapshotCount_, gridElements_}; }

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

template void SnapshotWriter::write(const HostParticles<2>&, double);
template void SnapshotWriter::write(const HostParticles<3>&, double);

}  // namespace trimps
