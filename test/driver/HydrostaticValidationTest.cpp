//! \file HydrostaticValidationTest.cpp
//! Validation against hydrostatics, p = rho g (H - y), on the seed's tank at a CI-sized spacing,
//! driven through the library API (a ParameterList and a communicator, as an embedding code would).
//! The three methods run once each; the tests then check what the seed reports (Fig. 2):
//! CMPS-HS holds the hydrostatic bottom pressure, the water stays in the tank, and the bottom
//! pressure of CMPS and CMPS-HS fluctuates less than that of standard MPS.
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>

#include <cmath>
#include <map>
#include <numeric>

#include "trimps/driver/Simulation.hpp"

namespace {

// The case is the seed's (examples/hydrostatic): still water H = 0.2 m deep in a tank 0.404 m wide,
// l0 = 4 mm, dt = 1 ms, 2 s; the probe is the bottom-centre wall particle, half a spacing below the
// floor. It runs at the seed's own spacing because the finding it checks is resolution-bound: at
// l0 = 8 mm (measured, 5 s runs) standard MPS stays as quiet as CMPS, while at 4 mm its bottom
// pressure breaks into +-2000 Pa oscillations after about 1.1 s, as in the seed's Fig. 2.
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
  long long particles = 0;
};

HydrostaticRun run(const std::string& method) {
  trimps::SimulationOptions options;
  options.quiet = true;
  trimps::Simulation simulation(hydrostaticCase(method), Teuchos::DefaultComm<int>::getComm(), options);
  const auto& probe = simulation.probes().at(0);
  HydrostaticRun result;
  result.theory = density * gravity * (depth - probe.particleY);
  result.particles = simulation.particleCounts().total();
  const double initialTop = depth - spacing / 2;
  std::vector<double> samples;
  while (simulation.time() < endTime * (1.0 - 1.0e-12)) {
    simulation.step();
    const auto host = trimps::copyToHost(simulation.particles());
    if (simulation.time() >= windowStart) samples.push_back(simulation.probePressures().at(0));
    for (int i = 0; i < simulation.particles().numOwned; ++i) {
      if (host.kind(i) == trimps::kindCode(trimps::ParticleKind::Fluid)) {
        result.highestRise = std::max(result.highestRise, host.position(i, 1) - initialTop);
      }
    }
  }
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
    std::printf("[hydrostatic] %-8s mean %.1f Pa (theory %.1f, error %+.2f%%), std %.1f Pa, highest rise %.4f m\n",
                method.c_str(), r.meanPressure, r.theory, 100.0 * (r.meanPressure - r.theory) / r.theory,
                r.standardDeviation, r.highestRise);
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

// The seed's finding (Fig. 2): momentum conservation (CMPS) and the higher-order source (CMPS-HS)
// reduce the fluctuation of the bottom pressure relative to standard MPS.
TEST(HydrostaticValidation, CmpsFluctuatesLessThanMps) {
  EXPECT_LT(resultOf("CMPS").standardDeviation, resultOf("MPS").standardDeviation);
}

TEST(HydrostaticValidation, CmpsHsFluctuatesLessThanMps) {
  EXPECT_LT(resultOf("CMPS-HS").standardDeviation, resultOf("MPS").standardDeviation);
}
