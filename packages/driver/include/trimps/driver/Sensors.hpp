//! \file Sensors.hpp
//! Measurements a laboratory would take: wall pressure transducers (raw and averaged), the pressure
//! force on a wall segment, surface gauges and the surge front. Each is set up once from the case
//! and evaluated collectively on the distributed particles; the values go to sensors.csv.
#pragma once

#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "trimps/distribution/Collective.hpp"
#include "trimps/particles/ParticleSet.hpp"

namespace trimps {

//! A wall's inner face as a segment, for placing sensors on walls.
struct WallFace {
  std::string name;        //!< "left", "right", "bottom" (the tank), "<wall> segment k", "<obstacle> edge k"
  double ax, ay, bx, by;   //!< the face from a to b
  double nx, ny;           //!< unit normal pointing out of the fluid into the wall
};

class Sensors {
 public:
  Sensors() = default;

  //! Reads the sensor sections of the validated case and places each sensor, using the initial
  //! particles (every particle, before distribution). Throws CaseError naming the sensor when it is
  //! off any wall or inside one, when a force segment does not lie along one wall face, a gauge is
  //! outside the tank, a radius is smaller than the spacing, or two CSV columns would share a name.
  Sensors(const Teuchos::ParameterList& validatedCase, const HostParticles& initial, const std::string& source);

  bool empty() const { return columns_.empty(); }
  //! The CSV column names, in the order of evaluate()'s values.
  const std::vector<std::string>& columnNames() const { return columns_; }

  //! Collective: every sensor's value, from the owned particles of each rank.
  std::vector<double> evaluate(const ParticleSet& particles, const Comm& comm) const;

  //! For summary.json: what each sensor was attached to.
  struct PressureSensor {
    std::string name;
    double x, y, radius;
    long long wallParticle;  //!< the raw column's particle
    std::string face;
  };
  struct ForceSensor {
    std::string name;
    double x0, y0, x1, y1;
    std::string face;
    std::vector<long long> wallParticles;  //!< sorted global ids of the surface-layer particles summed
    double lengthPerParticle = 0.0;        //!< the segment's length over their number [m]
  };
  struct WaveGauge {
    std::string name;
    double x;
    bool volume = false;  //!< the volume measure (else the highest particle)
    double floor = 0.0;   //!< the floor's elevation under a volume gauge [m]
  };
  const std::vector<PressureSensor>& pressureSensors() const { return pressure_; }
  const std::vector<ForceSensor>& forceSensors() const { return force_; }
  const std::vector<WaveGauge>& waveGauges() const { return gauges_; }
  bool tracksSurgeFront() const { return surgeFront_; }

 private:
  std::vector<PressureSensor> pressure_;
  std::vector<ForceSensor> force_;
  std::vector<WaveGauge> gauges_;
  bool surgeFront_ = false;
  std::vector<std::string> columns_;
  double spacing_ = 0.0;
  double xMin_ = 0.0, xMax_ = 0.0;  // the tank interior (or the walls' extent) in x: gauges, front bins
};

//! Every wall face of the validated case's geometry: the tank's, the wall polylines' segments and
//! the obstacles' edges, each with its normal into the wall.
std::vector<WallFace> wallFaces(const Teuchos::ParameterList& validatedCase);

}  // namespace trimps
