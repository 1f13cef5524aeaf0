//! \file WriteIoSamples.cpp
//! Writes sample output for the checks that read it with other programs (ParaView, Python's json),
//! which are independent of TriMPS's own code and so catch format errors a round trip would hide.
//! Usage: write_io_samples <run-directory> <json-path> <3d-run-directory>
//!   <run-directory>: 2D snapshots and particles.xdmf, plus expected.json describing what they hold.
//!   <json-path>: a JSON document exercising escaping, nesting and non-finite numbers.
//!   <3d-run-directory>: the same for a 3D particle set (XDMF geometry XYZ, 3-component vectors).
#include <Kokkos_Core.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <vector>

#include "trimps/io/SnapshotWriter.hpp"
#include "trimps/io/SummaryWriter.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace {

constexpr int sampleParticleCount = 9;
const std::vector<double> sampleTimes = {0.0, 0.1, 0.25};

//! Global id of input row i: a fixed permutation, so that the writer has to sort.
long long sampleGlobalId(int i) { return (5 * i + 3) % sampleParticleCount + 100; }

double samplePressure(long long id, int snapshot) {
  return 1000.0 / 3.0 * static_cast<double>(id - 99) + snapshot * 0.1;
}
double sampleX(long long id, int snapshot) { return 0.01 * static_cast<double>(id % 3) + 0.001 * snapshot; }
double sampleY(long long id) { return 0.01 * static_cast<double>(id / 3); }
double sampleVelocityX(int snapshot) { return 0.5 * snapshot; }
double sampleVelocityY(long long id) { return -0.25 * static_cast<double>(id); }
// The third components of a 3D sample.
double sampleZ(long long id, int snapshot) { return 0.02 * static_cast<double>(id % 2) + 0.0005 * snapshot; }
double sampleVelocityZ(long long id, int snapshot) { return 0.125 * snapshot - 0.01 * static_cast<double>(id); }

//! The sample point or velocity of a particle, Dim components.
template <int Dim>
trimps::Json samplePoint(long long id, int snapshot) {
  trimps::Json point = trimps::Json::array({sampleX(id, snapshot), sampleY(id)});
  if (Dim == 3) point.push_back(sampleZ(id, snapshot));
  return point;
}
template <int Dim>
trimps::Json sampleVelocity(long long id, int snapshot) {
  trimps::Json velocity = trimps::Json::array({sampleVelocityX(snapshot), sampleVelocityY(id)});
  if (Dim == 3) velocity.push_back(sampleVelocityZ(id, snapshot));
  return velocity;
}

template <int Dim>
trimps::HostParticles<Dim> makeSample(int snapshot) {
  const int n = sampleParticleCount;
  trimps::HostParticles<Dim> p(n);
  for (int i = 0; i < n; ++i) {
    const long long id = sampleGlobalId(i);
    p.globalId(i) = id;
    p.position(i, 0) = sampleX(id, snapshot);
    p.position(i, 1) = sampleY(id);
    p.velocity(i, 0) = sampleVelocityX(snapshot);
    p.velocity(i, 1) = sampleVelocityY(id);
    if constexpr (Dim == 3) {
      p.position(i, 2) = sampleZ(id, snapshot);
      p.velocity(i, 2) = sampleVelocityZ(id, snapshot);
    }
    p.pressure(i) = samplePressure(id, snapshot);
    p.numberDensity(i) = 6.5 + 0.125 * static_cast<double>(id % 4);
    p.kind(i) = static_cast<int>(id % 3);
    p.freeSurface(i) = static_cast<int>(id % 2);
  }
  return p;
}

template <int Dim>
void writeSnapshotSample(const std::string& runDirectory) {
  // One process: the program's whole communicator is this rank, which writes every particle.
  trimps::SnapshotWriter writer(runDirectory, Teuchos::DefaultComm<int>::getComm());
  trimps::Json snapshots = trimps::Json::array();
  for (int s = 0; s < static_cast<int>(sampleTimes.size()); ++s) {
    writer.write(makeSample<Dim>(s), sampleTimes[s]);
    // Listed in increasing id, the row order the snapshot files must have.
    trimps::Json ids = trimps::Json::array(), pressure = trimps::Json::array(), points = trimps::Json::array(),
                 velocity = trimps::Json::array();
    for (long long id = 100; id < 100 + sampleParticleCount; ++id) {
      ids.push_back(id);
      pressure.push_back(samplePressure(id, s));
      points.push_back(samplePoint<Dim>(id, s));
      velocity.push_back(sampleVelocity<Dim>(id, s));
    }
    trimps::Json snapshot = trimps::Json::object();
    snapshot["time"] = sampleTimes[s];
    snapshot["id"] = std::move(ids);
    snapshot["pressure"] = std::move(pressure);
    snapshot["points"] = std::move(points);
    snapshot["velocity"] = std::move(velocity);
    snapshots.push_back(std::move(snapshot));
  }
  trimps::Json expected = trimps::Json::object();
  expected["dimension"] = Dim;
  expected["particle_count"] = sampleParticleCount;
  expected["point_arrays"] =
      trimps::Json::array({"pressure", "velocity", "number_density", "kind", "free_surface", "id"});
  expected["snapshots"] = std::move(snapshots);
  trimps::writeJsonFile((std::filesystem::path(runDirectory) / "expected.json").string(), expected);
}

void writeJsonSample(const std::string& path) {
  std::string controls;
  for (char c = 1; c < 0x20; ++c) controls.push_back(c);
  trimps::Json document = trimps::Json::object();
  document["quote \"and\" backslash \\"] = "tab\tnewline\nreturn\r/slash";
  document["controls"] = controls;
  document["utf8"] = "\xc3\xa9\xe2\x82\xac";
  document["numbers"] = trimps::Json::array({0.1, 0.5, 2.0, -0.0, 1e-310, 1.7976931348623157e308, 1.0 / 3.0});
  document["non_finite"] =
      trimps::Json::array({std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()});
  trimps::Json integers = trimps::Json::array();
  integers.push_back(0);
  integers.push_back(-7);
  integers.push_back(std::numeric_limits<long long>::max());
  integers.push_back(std::numeric_limits<long long>::min());
  integers.push_back(std::size_t{42});
  document["integers"] = std::move(integers);
  document["flags"] = trimps::Json::array({true, false, nullptr});
  trimps::Json nested = trimps::Json::object();
  nested["empty_object"] = trimps::Json::object();
  nested["empty_array"] = trimps::Json::array();
  trimps::Json deep = trimps::Json::object();
  deep["x"] = 1;
  nested["deep"] = trimps::Json::array({deep});
  document["nested"] = std::move(nested);
  trimps::writeJsonFile(path, document);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <run-directory> <json-path> <3d-run-directory>\n", argv[0]);
    return 2;
  }
  // The snapshot writer writes through MPI-IO, as in the trimps program.
  MPI_Init(&argc, &argv);
  int status = 0;
  {
    Kokkos::ScopeGuard kokkos(argc, argv);
    try {
      writeSnapshotSample<2>(argv[1]);
      writeJsonSample(argv[2]);
      writeSnapshotSample<3>(argv[3]);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "write_io_samples: %s\n", error.what());
      status = 1;
    }
  }
  MPI_Finalize();
  return status;
}
