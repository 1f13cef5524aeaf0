//! \file WavemakerTest.cpp
//! First-order piston wavemaker theory: the dispersion relation, Biesel's transfer function in its
//! shallow and deep limits, the CMPS-HS paper's regular wave, and the paddle motions (ramped sine, table).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "trimps/case/Wavemaker.hpp"

namespace {

constexpr double g = 9.81;
constexpr double pi = 3.14159265358979323846;

TEST(Wavemaker, WaveNumberSolvesTheDispersionRelation) {
  for (double h : {0.01, 0.05, 0.3, 1.0, 10.0, 100.0}) {
    for (double period : {0.5, 1.0, 1.7, 5.0, 20.0}) {
      const double omega = 2.0 * pi / period;
      const double k = trimps::waveNumber(omega, h, g);
      EXPECT_NEAR(g * k * std::tanh(k * h), omega * omega, 1.0e-12 * omega * omega) << "h " << h << " T " << period;
    }
  }
}

TEST(Wavemaker, WaveNumberHasTheShallowAndDeepLimits) {
  const double omega = 2.0 * pi / 20.0;  // a 20 s wave in 5 cm of water: kh ~ 0.02
  EXPECT_NEAR(trimps::waveNumber(omega, 0.05, g), omega / std::sqrt(g * 0.05), 1.0e-3 * omega / std::sqrt(g * 0.05));
  const double fast = 2.0 * pi / 0.5;  // a 0.5 s wave in 100 m: kh ~ 1600
  EXPECT_NEAR(trimps::waveNumber(fast, 100.0, g), fast * fast / g, 1.0e-12 * fast * fast / g);
}

TEST(Wavemaker, PistonTransferFunctionHasItsLimitsAndGrowsWithDepth) {
  EXPECT_NEAR(trimps::pistonHeightOverStroke(0.01) / 0.01, 1.0, 1.0e-4);  // shallow: H/S = kh
  EXPECT_NEAR(trimps::pistonHeightOverStroke(30.0), 2.0, 1.0e-12);        // deep: H/S = 2
  double previous = 0.0;
  for (double kh = 0.05; kh < 6.0; kh += 0.05) {
    const double ratio = trimps::pistonHeightOverStroke(kh);
    EXPECT_GT(ratio, previous);
    EXPECT_LT(ratio, 2.0);
    previous = ratio;
  }
  EXPECT_THROW(trimps::pistonHeightOverStroke(0.0), std::invalid_argument);
}

// The CMPS-HS paper's incident wave, H = 4.7 cm, T = 1.7 s, made in an offshore depth of 0.3 m: an
// intermediate-depth wave (kh ~ 0.68), below the breaking limits, with the stroke that
// first-order theory gives.
TEST(Wavemaker, DesignsTheSeedsWave) {
  const auto d = trimps::designRegularWave(0.047, 1.7, 0.3);
  std::printf("%s\n", d.describe().c_str());
  EXPECT_NEAR(g * d.waveNumber * std::tanh(d.kh), d.omega * d.omega, 1e-12);
  EXPECT_NEAR(d.wavelength * d.waveNumber, 2.0 * pi, 1e-12);
  EXPECT_GT(d.kh, 0.5);
  EXPECT_LT(d.kh, 1.0);
  EXPECT_NEAR(d.stroke * d.heightOverStroke, 0.047, 1e-15);
  EXPECT_FALSE(d.breaks());
  EXPECT_TRUE(trimps::designRegularWave(0.25, 1.7, 0.3).breaks());  // H/h = 0.83 > 0.78
  EXPECT_THROW(trimps::designRegularWave(-0.01, 1.7, 0.3), std::invalid_argument);
}

TEST(Wavemaker, RampedPistonStartsAtRestAndReachesTheStroke) {
  const double stroke = 0.04, period = 1.7;
  const trimps::PistonMotion motion(stroke, period, 2.0);
  EXPECT_EQ(motion.at(0.0).displacement, 0.0);
  EXPECT_EQ(motion.at(0.0).velocity, 0.0);
  EXPECT_EQ(motion.at(-1.0).displacement, 0.0);
  const double h = 1.0e-6;
  for (double t = 0.01; t < 6.0 * period; t += 0.0731) {  // velocity is the derivative
    const double slope = (motion.at(t + h).displacement - motion.at(t - h).displacement) / (2.0 * h);
    EXPECT_NEAR(motion.at(t).velocity, slope, 1.0e-6) << "t " << t;
  }
  const double rampEnd = 2.0 * period;  // continuous across the end of the ramp
  EXPECT_NEAR(motion.at(rampEnd - 1e-9).displacement, motion.at(rampEnd + 1e-9).displacement, 1e-9);
  EXPECT_NEAR(motion.at(rampEnd - 1e-9).velocity, motion.at(rampEnd + 1e-9).velocity, 1e-7);
  double highest = 0.0, lowest = 0.0;  // after the ramp: the full stroke
  for (double t = 3.0 * period; t < 4.0 * period; t += period / 1000.0) {
    highest = std::max(highest, motion.at(t).displacement);
    lowest = std::min(lowest, motion.at(t).displacement);
  }
  EXPECT_NEAR(highest - lowest, stroke, 1e-6);
}

TEST(Wavemaker, TabulatedMotionInterpolatesAndReadsCsv) {
  const std::string path = "wavemaker_motion_test.csv";
  {
    std::ofstream out(path);
    out << "# paddle motion\ntime,displacement\n0.0, 0.0\n0.5, 0.01\n1.0, -0.01\n";
  }
  const auto motion = trimps::TabulatedMotion::fromCsv(path);
  EXPECT_DOUBLE_EQ(motion.at(0.25).displacement, 0.005);
  EXPECT_DOUBLE_EQ(motion.at(0.25).velocity, 0.02);
  EXPECT_DOUBLE_EQ(motion.at(0.75).velocity, -0.04);
  EXPECT_DOUBLE_EQ(motion.at(2.0).displacement, -0.01);
  EXPECT_DOUBLE_EQ(motion.at(2.0).velocity, 0.0);
  {
    std::ofstream out(path);
    out << "0.0, 0.0\n0.5, 0.01\n0.5, 0.02\n";
  }
  EXPECT_THROW(trimps::TabulatedMotion::fromCsv(path), std::runtime_error);  // times not increasing
  {
    std::ofstream out(path);
    out << "0.0, 0.0\n0.5, x\n";
  }
  try {
    trimps::TabulatedMotion::fromCsv(path);
    ADD_FAILURE() << "accepted a non-numeric row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(trimps::TabulatedMotion::fromCsv("no/such/file.csv"), std::runtime_error);
  std::remove(path.c_str());
}

}  // namespace
