//! \file WavemakerFlumeTest.cpp
//! The piston wavemaker's moving wall in a flat flume (h = 0.1 m, 3 m long, l0 = 1 cm, CMPS-HS,
//! target H = 2 cm, T = 1 s, 2.5 s: the two-period ramp and half a period at full stroke): no
//! particle lost, no fluid behind the paddle, a wave at a gauge three depths away.
//! The generated period, wavenumber and height against first-order theory are checked by
//! test/waves/check_flat_flume.py (flat_flume_first_order_np2).
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <vector>

#include "trimps/case/Wavemaker.hpp"
#include "trimps/driver/Simulation.hpp"

namespace {

constexpr double spacing = 0.01;
constexpr double depth = 0.1;
constexpr double length = 3.0;
constexpr double height = 0.02;
constexpr double period = 1.0;
constexpr double gaugeX = 0.3;                      // three depths from the paddle
constexpr double windowStart = 1.5, endTime = 2.5;  // waves at the gauge, no reflection yet (it returns after ~7 s)

Teuchos::ParameterList flume() {
  Teuchos::ParameterList c("trimps");
  c.set("method", "CMPS-HS");
  c.sublist("particles").set("spacing", spacing);
  c.sublist("time").set("end", endTime).set("dt", 1.0e-3);
  c.sublist("geometry").sublist("tank").set("x max", length).set("height", 2.0 * depth);
  c.sublist("geometry")
      .sublist("fluid")
      .sublist("water")
      .set("x min", 0.0)
      .set("x max", length)
      .set("y min", 0.0)
      .set("y max", depth);
  c.sublist("wavemaker").set("enabled", true).set("height", height).set("period", period).set("depth", depth);
  c.sublist("wave gauges").sublist("gauge").set("x", gaugeX);
  return c;
}

struct FlumeRun {
  std::vector<double> time, surface;
  long long initialFluid = 0, finalFluid = 0;
  double worstIntrusion = -1.0;  // largest distance of a fluid particle's centre behind the paddle face [m]
  trimps::RegularWaveDesign design;
};

const FlumeRun& run() {
  static FlumeRun r = [] {
    FlumeRun out;
    trimps::SimulationOptions options;
    options.quiet = true;
    const auto comm = Teuchos::DefaultComm<int>::getComm();
    trimps::Simulation<2> simulation(flume(), comm, options);
    out.design = trimps::designRegularWave(height, period, depth);
    const trimps::PistonMotion paddle(out.design.stroke, period, 2.0, true);
    auto fluidCount = [&] {
      const auto& p = simulation.particles();
      long long n = 0;
      for (int i = 0; i < p.numOwned; ++i) n += trimps::isFluid(p.kind(i)) ? 1 : 0;
      return trimps::globalSum(*comm, n);
    };
    out.initialFluid = fluidCount();
    while (simulation.time() < endTime * (1.0 - 1.0e-12)) {
      simulation.step();
      const double face = paddle.at(simulation.time()).displacement;  // the tank's x min is 0
      const auto& p = simulation.particles();
      double intrusion = -1.0;
      for (int i = 0; i < p.numOwned; ++i)
        if (trimps::isFluid(p.kind(i))) intrusion = std::max(intrusion, face - p.position(i, 0));
      out.worstIntrusion = std::max(out.worstIntrusion, trimps::globalMaximum(*comm, intrusion));
      const auto values = simulation.sensorValues();
      if (simulation.time() >= windowStart) {
        out.time.push_back(simulation.time());
        out.surface.push_back(values.at(0));
      }
    }
    out.finalFluid = fluidCount();
    return out;
  }();
  return r;
}

TEST(WavemakerFlume, PaddleLosesNoParticleAndLetsNoFluidThrough) {
  const FlumeRun& r = run();
  EXPECT_EQ(r.finalFluid, r.initialFluid);
  // The paddle's first wall layer sits l0/2 behind its face: a fluid centre behind the face would be
  // in or through the wall. (Measured: the closest fluid centre stays 1.9 mm, 0.19 l0, in front.)
  std::cout << "closest fluid centre to the paddle face: " << -r.worstIntrusion << " m in front of it\n";
  EXPECT_LT(r.worstIntrusion, 0.0);
}

// The paddle makes waves: more than l0 from crest to trough at the gauge, half the target (the
// gauge reads the top particle, so still water stays within about l0/2 either side of its level).
TEST(WavemakerFlume, GaugeSeesTheGeneratedWave) {
  const FlumeRun& r = run();
  ASSERT_FALSE(r.surface.empty());
  const double mean = std::accumulate(r.surface.begin(), r.surface.end(), 0.0) / r.surface.size();
  std::vector<double> upCrossings;
  for (size_t k = 1; k < r.surface.size(); ++k)
    if (r.surface[k - 1] < mean && r.surface[k] >= mean) upCrossings.push_back(r.time[k]);
  const double highest = *std::max_element(r.surface.begin(), r.surface.end());
  const double lowest = *std::min_element(r.surface.begin(), r.surface.end());
  std::cout << "gauge at " << gaugeX << " m over " << windowStart << "-" << endTime << " s: H = " << highest - lowest
            << " m (target " << height << ", stroke " << r.design.stroke << " m), mean level " << mean
            << " m, up-crossings";
  for (double t : upCrossings) std::cout << " " << t;
  std::cout << "\n";
  EXPECT_GT(highest - lowest, spacing) << "no wave reached the gauge";
}

}  // namespace
