//! \file Wavemaker.cpp
#include "trimps/case/Wavemaker.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace trimps {

namespace {

constexpr double pi = 3.14159265358979323846;

void requirePositive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << "wavemaker: " << what << " must be positive and finite, got " << value;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

double waveNumber(double omega, double depth, double gravity) {
  requirePositive(omega, "the angular frequency");
  requirePositive(depth, "the depth");
  requirePositive(gravity, "gravity");
  const double deep = omega * omega / gravity;  // k in deep water
  // Fenton & McKee's explicit approximation, within 1.5 % everywhere: Newton converges in a few steps.
  double k = deep / std::pow(std::tanh(std::pow(deep * depth, 0.75)), 2.0 / 3.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double t = std::tanh(k * depth);
    const double residual = gravity * k * t - omega * omega;
    const double slope = gravity * (t + k * depth * (1.0 - t * t));
    const double step = residual / slope;
    k -= step;
    if (std::abs(step) <= 1.0e-15 * k) break;
  }
  return k;
}

double pistonHeightOverStroke(double kh) {
  requirePositive(kh, "kh");
  if (kh > 20.0) return 2.0;  // cosh and sinh overflow long after the ratio has reached 2
  return 2.0 * (std::cosh(2.0 * kh) - 1.0) / (std::sinh(2.0 * kh) + 2.0 * kh);
}

RegularWaveDesign designRegularWave(double height, double period, double depth, double gravity) {
  requirePositive(height, "the wave height");
  requirePositive(period, "the wave period");
  RegularWaveDesign d;
  d.height = height;
  d.period = period;
  d.depth = depth;
  d.gravity = gravity;
  d.omega = 2.0 * pi / period;
  d.waveNumber = waveNumber(d.omega, depth, gravity);
  d.wavelength = 2.0 * pi / d.waveNumber;
  d.kh = d.waveNumber * depth;
  d.heightOverStroke = pistonHeightOverStroke(d.kh);
  d.stroke = height / d.heightOverStroke;
  d.steepness = height / d.wavelength;
  d.steepnessLimit = 0.142 * std::tanh(d.kh);
  d.depthRatio = height / depth;
  d.ursell = height * d.wavelength * d.wavelength / (depth * depth * depth);
  return d;
}

std::string RegularWaveDesign::describe() const {
  std::ostringstream out;
  out << "wavemaker: H = " << height << " m, T = " << period << " s, depth at the paddle h = " << depth << " m\n"
      << "wavemaker: linear theory: L = " << wavelength << " m, kh = " << kh << ", H/S = " << heightOverStroke
      << ", stroke S = " << stroke << " m\n"
      << "wavemaker: checks: H/L = " << steepness << " (Miche limit " << steepnessLimit << "), H/h = " << depthRatio
      << " (limit " << depthRatioLimit << "), Ursell H L^2/h^3 = " << ursell
      << (ursell > 26.0 ? " (> 26: a nonlinear, cnoidal wave; first-order theory is approximate)" : "")
      << (breaks() ? "\nwavemaker: WARNING: the target wave exceeds a breaking limit at the paddle" : "");
  return out.str();
}

PistonMotion::PistonMotion(double stroke, double period, double rampPeriods, bool forwardOnly)
    : amplitude_(0.5 * stroke), omega_(2.0 * pi / period), rampTime_(rampPeriods * period), forwardOnly_(forwardOnly) {
  requirePositive(stroke, "the stroke");
  requirePositive(period, "the period");
  if (!(rampPeriods >= 0.0) || !std::isfinite(rampPeriods))
    throw std::invalid_argument("wavemaker: the ramp must be a non-negative number of periods");
}

PaddleState PistonMotion::at(double time) const {
  if (time <= 0.0) return {};
  double ramp = 1.0, rampRate = 0.0;
  if (time < rampTime_) {
    ramp = 0.5 * (1.0 - std::cos(pi * time / rampTime_));
    rampRate = 0.5 * pi / rampTime_ * std::sin(pi * time / rampTime_);
  }
  const double s = std::sin(omega_ * time), c = std::cos(omega_ * time);
  if (forwardOnly_) return {ramp * amplitude_ * (1.0 - c), amplitude_ * (rampRate * (1.0 - c) + ramp * omega_ * s)};
  return {ramp * amplitude_ * s, amplitude_ * (rampRate * s + ramp * omega_ * c)};
}

TabulatedMotion::TabulatedMotion(std::vector<double> times, std::vector<double> displacements)
    : times_(std::move(times)), displacements_(std::move(displacements)) {
  if (times_.empty() || times_.size() != displacements_.size())
    throw std::invalid_argument("wavemaker: a motion table needs as many displacements as times, at least one");
  for (size_t k = 0; k < times_.size(); ++k) {
    if (!std::isfinite(times_[k]) || !std::isfinite(displacements_[k]))
      throw std::invalid_argument("wavemaker: non-finite value in the motion table");
    if (k > 0 && !(times_[k] > times_[k - 1]))
      throw std::invalid_argument("wavemaker: the motion table's times must increase strictly");
  }
}

TabulatedMotion TabulatedMotion::fromCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("wavemaker: cannot open the motion file '" + path + "'");
  std::vector<double> times, displacements;
  std::string line;
  int number = 0;
  bool headerAllowed = true;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double t = 0.0, x = 0.0;
    std::string rest;
    if (!(fields >> t >> x) || (fields >> rest)) {
      if (headerAllowed) {
        headerAllowed = false;
        continue;
      }
      throw std::runtime_error("wavemaker: " + path + ":" + std::to_string(number) +
                               ": expected two numbers, time and displacement");
    }
    headerAllowed = false;
    times.push_back(t);
    displacements.push_back(x);
  }
  try {
    return TabulatedMotion(times, displacements);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

PaddleState TabulatedMotion::at(double time) const {
  if (time <= times_.front()) return {displacements_.front(), 0.0};
  if (time >= times_.back()) return {displacements_.back(), 0.0};
  const auto upper = std::upper_bound(times_.begin(), times_.end(), time);
  const size_t k = static_cast<size_t>(upper - times_.begin());
  const double slope = (displacements_[k] - displacements_[k - 1]) / (times_[k] - times_[k - 1]);
  return {displacements_[k - 1] + slope * (time - times_[k - 1]), slope};
}

}  // namespace trimps
