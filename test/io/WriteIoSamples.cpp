//! \file WriteIoSamples.cpp
//! Writes sample output for the checks that read it with other programs (ParaView, Python's json),
//! which are independent of TriMPS's own code and so catch format errors a round trip would hide.
//! Usage: write_io_samples <run-directory> <json-path>
//!   <run-directory>: snapshots and particles.xdmf, plus expected.json describing what they hold.
//!   <json-path>: a JSON document exercising escaping, nesting and non-finite numbers.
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

trimps::HostParticles makeSample(int snapshot) {
  const int n = sampleParticleCount;
  trimps::HostParticles p(n);
  for (int i = 0; i < n; ++i) {
    const long long id = sampleGlobalId(i);
    p.globalId(i) = id;
    p.position(i, 0) = sampleX(id, snapshot);
    p.position(i, 1) = sampleY(id);
    p.velocity(i, 0) = sampleVelocityX(snapshot);
    p.velocity(i, 1) = sampleVelocityY(id);
    p.pressure(i) = samplePressure(id, snapshot);
    p.numberDensity(i) = 6.5 + 0.125 * static_cast<double>(id % 4);
    p.kind(i) = static_cast<int>(id % 3);
    p.freeSurface(i) = static_cast<int>(id % 2);
  }
  return p;
}

void writeSnapshotSample(const std::string& runDirectory) {
  // One process: the program's whole communicator is this rank, which writes every particle.
  trimps::SnapshotWriter writer(runDirectory, Teuchos::DefaultComm<int>::getComm());
  trimps::JsonValue snapshots = trimps::JsonValue::array();
  for (int s = 0; s < static_cast<int>(sampleTimes.size()); ++s) {
    writer.write(makeSample(s), sampleTimes[s]);
    // Listed in increasing id, the row order the snapshot files must have.
    trimps::JsonValue ids = trimps::JsonValue::array(), pressure = trimps::JsonValue::array(),
                      points = trimps::JsonValue::array(), velocity = trimps::JsonValue::array();
    for (long long id = 100; id < 100 + sampleParticleCount; ++id) {
      ids.push(id);
      pressure.push(samplePressure(id, s));
      points.push(trimps::JsonValue::array().push(sampleX(id, s)).push(sampleY(id)));
      velocity.push(trimps::JsonValue::array().push(sampleVelocityX(s)).push(sampleVelocityY(id)));
    }
    snapshots.push(trimps::JsonValue::object()
                       .set("time", sampleTimes[s])
                       .set("id", std::move(ids))
                       .set("pressure", std::move(pressure))
                       .set("points", std::move(points))
                       .set("velocity", std::move(velocity)));
  }
  trimps::writeJsonFile((std::filesystem::path(runDirectory) / "expected.json").string(),
                        trimps::JsonValue::object()
                            .set("particle_count", sampleParticleCount)
                            .set("point_arrays", trimps::JsonValue::array()
                                                     .push("pressure")
                                                     .push("velocity")
                                                     .push("number_density")
                                                     .push("kind")
                                                     .push("free_surface")
                                                     .push("id"))
                            .set("snapshots", std::move(snapshots)));
}

void writeJsonSample(const std::string& path) {
  std::string controls;
  for (char c = 1; c < 0x20; ++c) controls.push_back(c);
  trimps::writeJsonFile(
      path,
      trimps::JsonValue::object()
          .set("quote \"and\" backslash \\", "tab\tnewline\nreturn\r/slash")
          .set("controls", controls)
          .set("utf8", "\xc3\xa9\xe2\x82\xac")
          .set("numbers", trimps::JsonValue::array()
                              .push(0.1)
                              .push(0.5)
                              .push(2.0)
                              .push(-0.0)
                              .push(1e-310)
                              .push(1.7976931348623157e308)
                              .push(1.0 / 3.0))
          .set("non_finite", trimps::JsonValue::array()
                                 .push(std::numeric_limits<double>::infinity())
                                 .push(-std::numeric_limits<double>::infinity())
                                 .push(std::numeric_limits<double>::quiet_NaN()))
          .set("integers", trimps::JsonValue::array()
                               .push(0)
                               .push(-7)
                               .push(std::numeric_limits<long long>::max())
                               .push(std::numeric_limits<long long>::min())
                               .push(std::size_t{42}))
          .set("flags", trimps::JsonValue::array().push(true).push(false).push(trimps::JsonValue()))
          .set("nested", trimps::JsonValue::object()
                             .set("empty_object", trimps::JsonValue::object())
                             .set("empty_array", trimps::JsonValue::array())
                             .set("deep", trimps::JsonValue::array().push(trimps::JsonValue::object().set("x", 1)))));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s <run-directory> <json-path>\n", argv[0]);
    return 2;
  }
  // The snapshot writer writes through MPI-IO, as in the trimps program.
  MPI_Init(&argc, &argv);
  int status = 0;
  {
    Kokkos::ScopeGuard kokkos(argc, argv);
    try {
      writeSnapshotSample(argv[1]);
      writeJsonSample(argv[2]);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "write_io_samples: %s\n", error.what());
      status = 1;
    }
  }
  MPI_Finalize();
  return status;
}
