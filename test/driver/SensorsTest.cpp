//! \file SensorsTest.cpp
//! Wall pressure sensors, the force sensor, the wave gauge and the surge front on still water
//! (l0 = 8 mm, H = 0.2 m, 0.4 m wide, dt = 1 ms, 1 s), against hydrostatics: p = rho g (H - y) on the
//! side wall and F = rho g H^2 / 2 per unit width on it; plus the placement errors a user can make.
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "trimps/case/CaseDescription.hpp"
#include "trimps/case/CaseError.hpp"
#include "trimps/case/CaseSchema.hpp"
#include "trimps/driver/Simulation.hpp"
#include "trimps/measurement/Sensors.hpp"

namespace {

constexpr double spacing = 0.008;
constexpr double depth = 0.2;
constexpr double width = 0.4;
constexpr double density = 1000.0;
constexpr double gravity = 9.81;
constexpr double endTime = 1.0;
constexpr double windowStart = 0.5;                          // after the start-up transient
const std::vector<double> sensorHeights{0.148, 0.1, 0.052};  // on wall-particle rows: (j + 1/2) l0

Teuchos::ParameterList stillWater(const std::string& method) {
  Teuchos::ParameterList c("trimps");
  c.set("method", method);
  c.sublist("particles").set("spacing", spacing);
  c.sublist("time").set("end", endTime).set("dt", 1.0e-3);
  c.sublist("geometry").sublist("tank").set("x max", width).set("height", 0.28);
  c.sublist("geometry")
      .sublist("fluid")
      .sublist("water")
      .set("x min", 0.0)
      .set("x max", width)
      .set("y min", 0.0)
      .set("y max", depth);
  for (size_t k = 0; k < sensorHeights.size(); ++k) {
    c.sublist("pressure sensors")
        .sublist("left " + std::to_string(k))
        .set("x", 0.0)
        .set("y", sensorHeights[k])
        .set("radius", 3.0 * spacing);
  }
  c.sublist("force sensors").sublist("left wall").set("x0", 0.0).set("y0", 0.0).set("x1", 0.0).set("y1", 0.28);
  c.sublist("wave gauges").sublist("middle").set("x", width / 2);
  // Half a spacing off the middle gauge's position relative to the lattice (2.5 l0 from it), so the
  // two gauges see the lattice's columns at different offsets.
  c.sublist("wave gauges")
      .sublist("middle volume")
      .set("x", width / 2 + 0.02)
      .set("measure", "volume")
      .set("floor", 0.0);
  c.sublist("surge front").set("enabled", true);
  return c;
}

struct Series {
  std::map<std::string, std::vector<double>> values;  // by column, over the window
  double mean(const std::string& name) const {
    const auto& v = values.at(name);
    return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  }
  double deviation(const std::string& name) const {
    const double m = mean(name);
    double sum = 0.0;
    for (double x : values.at(name)) sum += (x - m) * (x - m);
    return std::sqrt(sum / values.at(name).size());
  }
};

Series run(const std::string& method) {
  trimps::SimulationOptions options;
  options.quiet = true;
  trimps::Simulation<2> simulation(stillWater(method), Teuchos::DefaultComm<int>::getComm(), options);
  const auto& names = simulation.sensors().columnNames();
  Series s;
  while (simulation.time() < endTime * (1.0 - 1.0e-12)) {
    simulation.step();
    const auto v = simulation.sensorValues();
    if (simulation.time() < windowStart) continue;
    for (size_t k = 0; k < names.size(); ++k) s.values[names[k]].push_back(v[k]);
  }
  return s;
}

const Series& runOnce(const std::string& method) {
  static std::map<std::string, Series> runs;
  if (!runs.count(method)) runs[method] = run(method);
  return runs.at(method);
}

// CMPS-HS, the CMPS-HS paper's method. Tolerance 5 %: its bottom pressure on the 4 mm tank sits 4.8 % above
// theory after 2 s (the HS source drifts, docs/validation.md), and the wall particles read it on the boundary
// (measured here: +0.6, +1.3 and +1.3 % for the averages, +0.4 % for the force).
TEST(Sensors, AveragedWallPressureReadsHydrostaticsAtSeveralDepths) {
  const Series& s = runOnce("CMPS-HS");
  for (size_t k = 0; k < sensorHeights.size(); ++k) {
    const double theory = density * gravity * (depth - sensorHeights[k]);
    const double measured = s.mean("left " + std::to_string(k) + " average");
    std::cout << "y = " << sensorHeights[k] << ": average " << measured << " Pa, raw "
              << s.mean("left " + std::to_string(k) + " raw") << " Pa, theory " << theory << " Pa\n";
    EXPECT_NEAR(measured, theory, 0.05 * theory) << "sensor at y = " << sensorHeights[k];
  }
}

TEST(Sensors, ForceOnTheSideWallIsHalfRhoGHSquared) {
  const Series& s = runOnce("CMPS-HS");
  const double theory = 0.5 * density * gravity * depth * depth;
  std::cout << "force " << s.mean("left wall") << " N/m, theory " << theory << " N/m\n";
  EXPECT_NEAR(s.mean("left wall"), theory, 0.05 * theory);
}

// Standard MPS: its wall particles' pressures scatter from particle to particle, which is what the
// average is for (measured: std 64-69 Pa against 85-88 Pa raw). CMPS-HS's fluctuation at 8 mm is a
// coherent sloshing of the whole column, which no average over 3 l0 can remove, so it is not used here.
TEST(Sensors, AveragedSensorFluctuatesLessThanTheRawParticle) {
  const Series& s = runOnce("MPS");
  for (size_t k = 0; k < sensorHeights.size(); ++k) {
    const std::string name = "left " + std::to_string(k);
    std::cout << name << ": std " << s.deviation(name + " average") << " Pa averaged, " << s.deviation(name + " raw")
              << " Pa raw\n";
    EXPECT_LT(s.deviation(name + " average"), s.deviation(name + " raw")) << name;
  }
}

// The gauge sees the still surface (the top of the highest particle, H); the front of water that fills
// the tank is the right wall's face. CMPS-HS lets the column settle by up to 2 % of H (docs/validation.md).
TEST(Sensors, GaugeAndFrontOfStillWater) {
  const Series& s = runOnce("CMPS-HS");
  EXPECT_NEAR(s.mean("middle"), depth, 0.02 * depth);
  EXPECT_NEAR(s.mean("surge front"), width, 0.5 * spacing);
}

// The volume gauge counts fluid area, l0^2 a particle, under a hat window 4 l0 wide: on the
// initial lattice the hat weights of the columns sum to one wherever the gauge sits (a hat whose
// half-width is a whole number of spacings is a partition of unity), so it reads the depth exactly
// (to round-off); later only particles' sideways drift across the window changes it, which in
// still water is a small fraction of l0: 0.5 % of H bounds it (measured below).
TEST(Sensors, VolumeGaugeReadsTheStillWaterDepth) {
  trimps::SimulationOptions options;
  options.quiet = true;
  trimps::Simulation<2> simulation(stillWater("CMPS-HS"), Teuchos::DefaultComm<int>::getComm(), options);
  const auto& names = simulation.sensors().columnNames();
  const size_t column = std::find(names.begin(), names.end(), "middle volume") - names.begin();
  ASSERT_LT(column, names.size());
  EXPECT_NEAR(simulation.sensorValues()[column], depth, 1.0e-12) << "on the initial lattice";

  const Series& s = runOnce("CMPS-HS");
  std::cout << "volume gauge: mean " << s.mean("middle volume") << " m (std " << s.deviation("middle volume")
            << "); top gauge: mean " << s.mean("middle") << " m (std " << s.deviation("middle") << ")\n";
  EXPECT_NEAR(s.mean("middle volume"), depth, 0.005 * depth);
}

// Standard MPS, whose surface particles jitter: the top measure follows the highest one, the
// volume measure averages the strip, so it fluctuates less.
TEST(Sensors, VolumeGaugeFluctuatesLessThanTheTopGauge) {
  const Series& s = runOnce("MPS");
  std::cout << "MPS: std " << s.deviation("middle volume") << " m volume, " << s.deviation("middle") << " m top\n";
  EXPECT_LT(s.deviation("middle volume"), s.deviation("middle"));
}

void expectRejected(Teuchos::ParameterList c, const std::string& fragment) {
  try {
    trimps::Simulation<2> simulation(c, Teuchos::DefaultComm<int>::getComm());
    ADD_FAILURE() << "accepted a case that should fail with '" << fragment << "'";
  } catch (const trimps::CaseError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// What the averaged sensor reads, on the initial particles with pressures set by hand (no flow):
// the (1 - r/R)^2-weighted mean over the wall and fluid particles in the disc, dummies left out, and
// whatever sign the pressures have (the column is the PPE's solution, unclamped).
struct HandSetSensors {
  Teuchos::ParameterList validated;
  trimps::ParticleSet<2> particles;
  trimps::HostParticles<2> host;
  std::unique_ptr<trimps::Sensors> sensors;
  explicit HandSetSensors(double radius) {
    Teuchos::ParameterList c = stillWater("CMPS-HS");
    c.remove("force sensors");
    c.remove("wave gauges");
    c.sublist("surge front").set("enabled", false);
    c.remove("pressure sensors");
    // y = 0.1 is a wall-particle row ((j + 1/2) l0): the disc is symmetric about it
    c.sublist("pressure sensors").sublist("s").set("x", 0.0).set("y", 0.1).set("radius", radius);
    validated = trimps::validateCase(c, "test");
    particles = trimps::buildInitialParticles(validated);
    host = trimps::copyToHost(particles);
    sensors = std::make_unique<trimps::Sensors>(trimps::describeCase(c, "test").sensors);
  }
  // p(x, y) on each kind; returns {raw, average}
  template <class Field>
  std::pair<double, double> read(Field field) {
    for (int i = 0; i < host.size(); ++i)
      host.pressure(i) = field(host.position(i, 0), host.position(i, 1), host.kind(i));
    Kokkos::deep_copy(particles.pressure, host.pressure);
    const auto v = sensors->evaluate(particles, *Teuchos::DefaultComm<int>::getComm());
    return {v[0], v[1]};
  }
};

TEST(Sensors, AverageOfALinearFieldIsItsValueAtTheCentreAndIgnoresDummies) {
  for (double radius : {spacing, 2.0 * spacing, 3.1 * spacing}) {
    HandSetSensors h(radius);
    const auto dummy = trimps::kindCode(trimps::ParticleKind::Dummy);
    // linear in y (symmetric disc: exact) and in x (the disc is one-sided, wall behind, fluid in
    // front: the mean is the field at the weighted centroid, which the test does not pin); dummies
    // hold a huge value that must not leak in
    const auto [raw, average] =
        h.read([&](double, double y, int kind) { return kind == dummy ? 1.0e9 : 5000.0 - 20000.0 * (y - 0.1); });
    EXPECT_NEAR(average, 5000.0, 1.0e-6) << "R = " << radius;
    EXPECT_NEAR(raw, 5000.0, 1.0e-6) << "the raw column is the wall particle on the sensor's row";
  }
}

TEST(Sensors, NegativePressuresAreReportedUnclamped) {
  HandSetSensors h(2.0 * spacing);
  const auto [raw, average] = h.read([](double, double, int) { return -300.0; });
  EXPECT_NEAR(raw, -300.0, 1.0e-9);
  EXPECT_NEAR(average, -300.0, 1.0e-9);
}

TEST(Sensors, AverageWeightsFallOffAsTheSquareOfOneMinusDistanceOverRadius) {
  // One particle at a time carries 1 Pa: the average is then its weight over the sum of weights,
  // so the ratio for two particles is the ratio of their (1 - r/R)^2.
  HandSetSensors h(3.1 * spacing);
  const double R = 3.1 * spacing;
  std::vector<int> inside;
  for (int i = 0; i < h.host.size(); ++i) {
    const double r = std::hypot(h.host.position(i, 0), h.host.position(i, 1) - 0.1);
    if (r < R && trimps::carriesPressure(h.host.kind(i))) inside.push_back(i);
  }
  ASSERT_GT(inside.size(), 10u);
  double sum = 0.0;
  for (int i : inside) {
    const double r = std::hypot(h.host.position(i, 0), h.host.position(i, 1) - 0.1);
    sum += (1.0 - r / R) * (1.0 - r / R);
  }
  for (int k : {inside.front(), inside[inside.size() / 2], inside.back()}) {
    const auto [raw, average] = h.read([&](double x, double y, int) {
      return (x == h.host.position(k, 0) && y == h.host.position(k, 1)) ? 1.0 : 0.0;
    });
    const double r = std::hypot(h.host.position(k, 0), h.host.position(k, 1) - 0.1);
    EXPECT_NEAR(average, (1.0 - r / R) * (1.0 - r / R) / sum, 1.0e-12) << "particle at r = " << r;
  }
}

TEST(Sensors, PlacementErrorsAreRejectedWithTheSensorNamed) {
  auto offWall = stillWater("CMPS");
  offWall.sublist("pressure sensors").sublist("left 0").set("x", 0.05);
  expectRejected(offWall, "pressure sensors/left 0: (0.05, 0.148) is off any wall");
  auto insideWall = stillWater("CMPS");
  insideWall.sublist("pressure sensors").sublist("left 1").set("x", -0.02);
  expectRejected(insideWall, "pressure sensors/left 1: (-0.02, 0.1) lies 0.02 m inside the wall behind the left face");
  auto smallRadius = stillWater("CMPS");
  smallRadius.sublist("pressure sensors").sublist("left 2").set("radius", 0.5 * spacing);
  expectRejected(smallRadius, "left 2/radius: 0.004 m is smaller than the spacing");
  auto twoFaces = stillWater("CMPS");
  twoFaces.sublist("force sensors").sublist("left wall").set("y0", 0.1).set("x1", 0.2).set("y1", 0.0);
  expectRejected(twoFaces, "force sensors/left wall: the ends lie on different wall faces (left and bottom)");
  auto outsideGauge = stillWater("CMPS");
  outsideGauge.sublist("wave gauges").sublist("middle").set("x", 0.5);
  expectRejected(outsideGauge, "wave gauges/middle/x: 0.5 m is outside the tank interior");
  auto volumeAtWall = stillWater("CMPS");
  volumeAtWall.sublist("wave gauges").sublist("middle volume").set("x", 0.01);
  expectRejected(volumeAtWall, "wave gauges/middle volume: a volume gauge at x = 0.01 m is within 2 l0");
  auto clash = stillWater("CMPS");
  clash.sublist("wave gauges").sublist("left 0 raw").set("x", 0.1);
  expectRejected(clash, "two sensors give sensors.csv the column 'left 0 raw'");
}

}  // namespace
