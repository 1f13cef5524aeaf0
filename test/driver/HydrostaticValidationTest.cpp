//! \file HydrostaticValidationTest.cpp
//! Validation against hydrostatics, p = rho g (H - y), on the CMPS-HS paper's tank at a CI-sized spacing,
//! driven through the library API (a ParameterList and a communicator, as an embedding code would).
//! The three methods run once each; the tests then check what the CMPS-HS paper reports (Fig. 2):
//! CMPS-HS holds the hydrostatic bottom pressure, the water stays in the tank, and the bottom
//! pressure of CMPS and CMPS-HS fluctuates less than that of standard MPS.
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>

#include <cmath>
#include <map>
#include <numeric>

#include "trimps/driver/Simulation.hpp"

namespace {

// The case is the CMPS-HS paper's (examples/hydrostatic): still water H = 0.2 m deep in a tank 0.404 m wide,
// l0 = 4 mm, dt = 1 ms, 2 s; the probe is the bottom-centre wall particle, half a spacing below the
// floor. It runs at the CMPS-HS paper's own spacing because the finding it checks is resolution-bound: at
// l0 = 8 mm (measured, 5 s runs) standard MPS stays as quiet as CMPS, while at 4 mm its bottom
// pressure breaks into +-2000 Pa oscillations after about 1.1 s, as in the CMPS-HS paper's Fig. 2.
// Cost: ~6000 particles x 2000 steps x 3 methods, about 2-3 minutes on one core.
constexpr double spacing = 0.004;
constexpr double depth = 0.2;
constexpr double width = 0.404;
constexpr double endTime = 2.0;
constexpr double windowStart = 0.5;  // after the start-up transient, as in the example's statistics
constexpr double density = 1000.0;
constexpr double gravity = 9.81;

Teuchos::ParameterList hydrostaticCase(const std::string& method) {
  Teuchos::ParameterList c("trimps");
  c.set("method", method);
  c.sublist("particles").set("spacing", spacing);
  c.sublist("time").set("end", endTime).set("dt", 1.0e-3);
  auto& tank = c.sublist("geometry").sublist("tank");
  tank.set("x max", width).set("height", 0.28);
  auto& water = c.sublist("geometry").sublist("fluid").sublist("water");
  water.set("x min", 0.0).set("x max", width).set("y min", 0.0).set("y max", depth);
  auto& probe = c.sublist("probes").sublist("bottom centre");
  probe.set("x", width / 2).set("y", -spacing / 2).set("kind", "wall");
  return c;
}

struct HydrostaticRun {
  double meanPressure = 0.0;
  double standardDeviation = 0.0;
  double theory = 0.0;
  double highestRise = 0.0;  // highest fluid particle above its initial surface, over the run [m]
  double centreDrift = 0.0;  // rise of the fluid's centre of mass from t = 1 s to the end [m]
  long long particles = 0;
};

// Mean height of the owned fluid particles (one rank: all of them).
double fluidCentreHeight(const trimps::Simulation<2>& simulation) {
  const auto host = trimps::copyToHost(simulation.particles());
  double sum = 0.0;
  long long count = 0;
  for (int i = 0; i < simulation.particles().numOwned; ++i) {
    if (host.kind(i) != trimps::kindCode(trimps::ParticleKind::Fluid)) continue;
    sum += host.position(i, 1);
    ++count;
  }
  return sum / count;
}

HydrostaticRun run(const std::string& method) {
  trimps::SimulationOptions options;
  options.quiet = true;
  trimps::Simulation<2> simulation(hydrostaticCase(method), Teuchos::DefaultComm<int>::getComm(), options);
  const auto& probe = simulation.probes().at(0);
  HydrostaticRun result;
  result.theory = density * gravity * (depth - probe.particleY);
  result.particles = simulation.particleCounts().total();
  const double initialTop = depth - spacing / 2;
  std::vector<double> samples;
  double centreAtOneSecond = NAN;
  while (simulation.time() < endTime * (1.0 - 1.0e-12)) {
    simulation.step();
    if (std::isnan(centreAtOneSecond) && simulation.time() >= 1.0 - 1.0e-9)
      centreAtOneSecond = fluidCentreHeight(simulation);
    const auto host = trimps::copyToHost(simulation.particles());
    if (simulation.time() >= windowStart) samples.push_back(simulation.probePressures().at(0));
    for (int i = 0; i < simulation.particles().numOwned; ++i) {
      if (host.kind(i) == trimps::kindCode(trimps::ParticleKind::Fluid)) {
        result.highestRise = std::max(result.highestRise, host.position(i, 1) - initialTop);
      }
    }
  }
  result.centreDrift = fluidCentreHeight(simulation) - centreAtOneSecond;
  result.meanPressure = std::accumulate(samples.begin(), samples.end(), 0.0) / samples.size();
  double sumSquares = 0.0;
  for (double p : samples) sumSquares += (p - result.meanPressure) * (p - result.meanPressure);
  result.standardDeviation = std::sqrt(sumSquares / samples.size());
  return result;
}

const HydrostaticRun& resultOf(const std::string& method) {
  static std::map<std::string, HydrostaticRun> cache;
  auto it = cache.find(method);
  if (it == cache.end()) {
    it = cache.emplace(method, run(method)).first;
    const auto& r = it->second;
    std::printf(
        "[hydrostatic] %-8s mean %.1f Pa (theory %.1f, error %+.2f%%), std %.1f Pa, highest rise %.4f m, "
        "centre of mass 1-2 s %+.4f mm\n",
        method.c_str(), r.meanPressure, r.theory, 100.0 * (r.meanPressure - r.theory) / r.theory, r.standardDeviation,
        r.highestRise, 1000.0 * r.centreDrift);
  }
  return it->second;
}

}  // namespace

// CMPS-HS holds the column up: the bottom pressure averaged over 0.5-2 s is within 6 % of
// rho g (H - y). 6 %: between its one-step spikes our CMPS-HS settles a few per cent above theory
// (measured +4.8 % at l0 = 4 mm, +1.5 to +3.4 % at 8 mm); the pure HS source corrects velocity
// divergence, not the accumulated density error. The MPS free-surface convention alone (p = 0 on
// the top particle row, l0/2 below the still-water level) is worth 1 %. A wrong HS sign gives
// negative or collapsing pressure, far outside.
TEST(HydrostaticValidation, CmpsHsBottomPressureMatchesTheory) {
  const auto& r = resultOf("CMPS-HS");
  EXPECT_NEAR(r.meanPressure, r.theory, 0.06 * r.theory);
}

// The water stays in the tank: no fluid particle ever rises more than two spacings above the
// initial surface (a standing column has no reason to lift a particle at all; two spacings leave
// room for the surface's sub-particle ripple).
TEST(HydrostaticValidation, CmpsHsWaterStaysInTank) {
  const auto& r = resultOf("CMPS-HS");
  EXPECT_LT(r.highestRise, 2.0 * spacing);
}

// The CMPS-HS paper's finding (Fig. 2): momentum conservation (CMPS) and the higher-order source (CMPS-HS)
// reduce the fluctuation of the bottom pressure relative to standard MPS.
TEST(HydrostaticValidation, CmpsFluctuatesLessThanMps) {
  EXPECT_LT(resultOf("CMPS").standardDeviation, resultOf("MPS").standardDeviation);
}

TEST(HydrostaticValidation, CmpsHsFluctuatesLessThanMps) {
  EXPECT_LT(resultOf("CMPS-HS").standardDeviation, resultOf("MPS").standardDeviation);
}

// The enhanced method holds hydrostatics: the bottom pressure over 0.5-2 s
// within 1 % of rho g (H - y) and its standard deviation at most 1 % of it. Measured at l0 = 4 mm:
// -0.59 %, std 4.5 Pa (0.23 %). What keeps it there: the space potential puts p = 0 at the free
// surface, half a spacing above the top particles (without it -1.38 %, the l0 / 2 offset of p = 0 on
// the particle centres); the mixed source (gamma = 0.01) holds the number density (without it the
// standard deviation is 372 Pa); CMPS-HS misses both (+4.8 %, 504 Pa).
TEST(HydrostaticValidation, EnhancedBottomPressureWithinOnePercent) {
  const auto& r = resultOf("enhanced");
  EXPECT_NEAR(r.meanPressure, r.theory, 0.01 * r.theory);
  EXPECT_LT(r.standardDeviation, 0.01 * r.theory);
}

// No drift: the fluid's centre of mass moves by less than 0.1 mm from 1 s to 2 s (measured -0.036 mm;
// CMPS-HS -0.27 mm, its dilated bottom rows relaxing; a column that settles as another open MPS code's HL column
// does, 8 mm in 2 s, moves 2 mm in that second), and no particle leaves the surface.
TEST(HydrostaticValidation, EnhancedDoesNotDrift) {
  const auto& r = resultOf("enhanced");
  EXPECT_LT(std::abs(r.centreDrift), 1.0e-4);
  EXPECT_LT(r.highestRise, 2.0 * spacing);
}
