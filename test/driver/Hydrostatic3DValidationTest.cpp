//! \file Hydrostatic3DValidationTest.cpp
//! The 3D solver against the 2D one and against hydrostatics on a y-invariant problem: still water
//! H = 0.1 m deep in a tank 0.2 m long, as a 2D case and as a 3D box 0.1 m wide, at the same spacing
//! l0 = 10 mm, run through the library API (Simulation<2> and Simulation<3>). Nothing in the problem
//! depends on y but the 3D tank's front and back walls, so the 3D bottom pressure must be close to
//! the 2D one: the test checks that the two agree within 2 % of rho g H for the enhanced method,
//! that both methods hold the column within 8 % of rho g (H + l0/2) in 3D, and that the water stays
//! in the tank.
//!
//! Tolerances. At H / l0 = 10 the 2D solver itself reads the bottom pressure low: measured (the mean
//! below, 0.25 to 0.5 s), enhanced -4.6 % in 2D and -5.3 % in 3D, CMPS-HS -6.5 % in 3D; at
//! H / l0 = 50 the 2D enhanced method is within 0.9 % (docs/validation.md). So 8 % bounds the coarse
//! resolution's error with margin; it is no check of the 3D operators' details, which the unit
//! tests pin (ThreeDimensionsTest).
//! 2 % between 2D and 3D is 2.6 times the measured 0.76 %: the two discretize the same column, and
//! the only differences are the third direction's neighbours and the front and back walls (the
//! averaged patch reaches 2 l0 from them).
#include <gtest/gtest.h>

#include <Teuchos_DefaultComm.hpp>

#include <cmath>
#include <string>

#include "trimps/driver/Simulation.hpp"

namespace {

constexpr double spacing = 0.01;
constexpr double depth = 0.1;
constexpr double length = 0.2;
constexpr double width = 0.1;  // 3D only
constexpr double endTime = 0.5;
constexpr double windowStart = 0.25;
constexpr double hydrostatic = 1000.0 * 9.81 * (depth + 0.5 * spacing);  // at the bottom wall particles' centres

Teuchos::ParameterList tankCase(int dimension, const std::string& method) {
  Teuchos::ParameterList c("trimps");
  c.set("dimension", dimension);
  c.set("method", method);
  c.sublist("particles").set("spacing", spacing);
  c.sublist("time").set("end", endTime).set("dt", 1.0e-3);
  auto& tank = c.sublist("geometry").sublist("tank");
  tank.set("x max", length).set("height", 0.15);
  auto& water = c.sublist("geometry").sublist("fluid").sublist("water");
  water.set("x min", 0.0).set("x max", length).set("y min", 0.0);
  if (dimension == 3) {
    tank.set("y max", width);
    water.set("y max", width).set("z min", 0.0).set("z max", depth);
  } else {
    water.set("y max", depth);
  }
  c.sublist("output").set("directory", std::string("hydrostatic_3d_validation/") + method + std::to_string(dimension));
  return c;
}

struct Column {
  double meanPressure = 0.0;  // over the central bottom wall particles and the window
  double standardDeviation = 0.0;
  double highest = 0.0;  // highest fluid particle over the run [m]
};

// The bottom wall particles (half a spacing below the floor) within 0.03 m of the centre in x (and y),
// averaged; then the time mean and standard deviation of that average over the window.
template <int Dim>
Column run(const std::string& method) {
  trimps::SimulationOptions options;
  options.quiet = true;
  trimps::Simulation<Dim> simulation(tankCase(Dim, method), Teuchos::DefaultComm<int>::getComm(), options);
  Column column;
  double sum = 0.0, sumOfSquares = 0.0;
  int samples = 0;
  while (simulation.time() < endTime * (1.0 - 1.0e-12)) {
    simulation.step();
    const auto host = trimps::copyToHost(simulation.particles());
    double pressure = 0.0;
    int count = 0;
    for (int i = 0; i < simulation.particles().numOwned; ++i) {
      const double height = host.position(i, Dim - 1);
      if (host.kind(i) == trimps::kindCode(trimps::ParticleKind::Fluid))
        column.highest = std::max(column.highest, height);
      if (host.kind(i) != trimps::kindCode(trimps::ParticleKind::Wall)) continue;
      if (std::abs(height + 0.5 * spacing) > 1e-9 || std::abs(host.position(i, 0) - 0.5 * length) > 0.03) continue;
      if (Dim == 3 && std::abs(host.position(i, 1) - 0.5 * width) > 0.03) continue;
      pressure += host.pressure(i);
      ++count;
    }
    EXPECT_GT(count, 0);
    if (simulation.time() < windowStart || count == 0) continue;
    pressure /= count;
    sum += pressure;
    sumOfSquares += pressure * pressure;
    ++samples;
  }
  column.meanPressure = sum / samples;
  column.standardDeviation =
      std::sqrt(std::max(0.0, sumOfSquares / samples - column.meanPressure * column.meanPressure));
  return column;
}

TEST(Hydrostatic3D, EnhancedAgreesWithTwoDimensionsAndHydrostatics) {
  const Column flat = run<2>("enhanced"), box = run<3>("enhanced");
  std::cout << "enhanced: 2D mean " << flat.meanPressure << " Pa (sd " << flat.standardDeviation << "), 3D mean "
            << box.meanPressure << " Pa (sd " << box.standardDeviation << "), rho g (H + l0/2) " << hydrostatic
            << " Pa\n";
  EXPECT_NEAR(box.meanPressure, flat.meanPressure, 0.02 * 1000.0 * 9.81 * depth);
  EXPECT_NEAR(box.meanPressure, hydrostatic, 0.08 * hydrostatic);
  EXPECT_LT(box.highest, depth + 2.0 * spacing);  // still water stays still
}

TEST(Hydrostatic3D, CmpsHsHoldsTheColumn) {
  const Column box = run<3>("CMPS-HS");
  std::cout << "CMPS-HS 3D: mean " << box.meanPressure << " Pa (sd " << box.standardDeviation << "), rho g (H + l0/2) "
            << hydrostatic << " Pa\n";
  EXPECT_NEAR(box.meanPressure, hydrostatic, 0.08 * hydrostatic);
  EXPECT_LT(box.highest, depth + 2.0 * spacing);
}

}  // namespace
