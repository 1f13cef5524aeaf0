//! \file Wavemaker.hpp
//! First-order piston wavemaker theory (Biesel's transfer function) and the paddle motion it
//! prescribes: the groundwork of the wave flume. Pure functions, no particles.
#pragma once

#include <string>
#include <vector>

namespace trimps {

//! The wave number k [1/m] of a linear wave of angular frequency omega [rad/s] in water of depth
//! h [m]: the root of omega^2 = g k tanh(k h), by Newton's method from the shallow/deep blend of
//! Fenton & McKee. Throws std::invalid_argument unless omega, h and g are positive and finite.
double waveNumber(double omega, double depth, double gravity);

//! H/S of a piston wavemaker: 2 (cosh 2kh - 1) / (sinh 2kh + 2kh). Tends to kh in shallow water
//! and to 2 in deep water.
double pistonHeightOverStroke(double kh);

//! A regular wave design: the target height and period in a flume of still-water depth h at the
//! paddle, the linear wave it corresponds to, the stroke that makes it, and the checks that first-
//! order theory is applicable.
struct RegularWaveDesign {
  double height = 0.0, period = 0.0, depth = 0.0, gravity = 9.81;
  double omega = 0.0;       //!< 2 pi / T
  double waveNumber = 0.0;  //!< k
  double wavelength = 0.0;  //!< 2 pi / k
  double kh = 0.0;
  double heightOverStroke = 0.0;
  double stroke = 0.0;            //!< S, the paddle's full excursion [m]
  double steepness = 0.0;         //!< H / L
  double steepnessLimit = 0.0;    //!< Miche: 0.142 tanh(kh)
  double depthRatio = 0.0;        //!< H / h
  double depthRatioLimit = 0.78;  //!< McCowan's solitary-wave breaking limit
  double ursell = 0.0;            //!< H L^2 / h^3: above about 26, first-order (Stokes) theory is poor
  bool breaks() const { return steepness > steepnessLimit || depthRatio > depthRatioLimit; }
  //! The design and its checks as lines of text, for the run's log.
  std::string describe() const;
};

//! Throws std::invalid_argument on a non-positive height, period or depth.
RegularWaveDesign designRegularWave(double height, double period, double depth, double gravity = 9.81);

//! The paddle's displacement from its rest position, and its velocity.
struct PaddleState {
  double displacement = 0.0;  //!< [m], positive towards the fluid
  double velocity = 0.0;      //!< [m/s]
};

//! Regular waves: x(t) = r(t) (S/2) sin(omega t), with the ramp r(t) = (1 - cos(pi t / t_r)) / 2 for
//! t < t_r = rampPeriods T and 1 after, so displacement, velocity and acceleration start at 0 and
//! are continuous.
class PistonMotion {
 public:
  //! forwardOnly: oscillate about S/2 ahead of the rest position, x(t) = r(t) (S/2) (1 - cos omega t),
  //! so the paddle never moves behind the wall it starts from (the same wave; a flume S/2 shorter).
  PistonMotion(double stroke, double period, double rampPeriods, bool forwardOnly = false);
  PaddleState at(double time) const;

 private:
  double amplitude_, omega_, rampTime_;
  bool forwardOnly_;
};

//! A paddle motion given as a time series (t_k, x_k), linearly interpolated: the velocity is the
//! slope of the interval holding t; before the first sample the paddle rests at x_0, after the last
//! at x_n. Times must increase strictly (std::invalid_argument otherwise).
class TabulatedMotion {
 public:
  TabulatedMotion(std::vector<double> times, std::vector<double> displacements);
  //! Reads a two-column CSV (time, displacement), '#' comments and one optional header line.
  //! Throws std::runtime_error naming the file and line on bad input.
  static TabulatedMotion fromCsv(const std::string& path);
  PaddleState at(double time) const;

 private:
  std::vector<double> times_, displacements_;
};

}  // namespace trimps
