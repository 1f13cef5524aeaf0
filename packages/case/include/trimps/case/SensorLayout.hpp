//! \file SensorLayout.hpp
//! Where the case's measurements sit: probes (followed particles), wall pressure transducers, force
//! segments, surface gauges and the surge front, placed once on the initial particles and checked
//! there. The measurement package evaluates them during the run.
#pragma once

#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>

#include "trimps/geometry/BoxGeometry.hpp"
#include "trimps/geometry/Geometry.hpp"

namespace trimps {

//! A probe: a named particle, chosen by position at t = 0 and followed by global id.
struct Probe {
  std::string name;
  double x = 0.0, y = 0.0, z = 0.0;                          //!< the requested point (z: 3D only)
  long long globalId = -1;                                   //!< the particle followed
  double distance = 0.0;                                     //!< from the point to the chosen particle at t = 0
  double particleX = 0.0, particleY = 0.0, particleZ = 0.0;  //!< the chosen particle's position at t = 0
};

//! A wall's inner face as a segment, for placing sensors on walls.
struct WallFace {
  std::string name;       //!< "left", "right", "bottom" (the tank), "<wall> segment k", "<obstacle> edge k"
  double ax, ay, bx, by;  //!< the face from a to b
  double nx, ny;          //!< unit normal pointing out of the fluid into the wall
};

//! A wall pressure transducer: the raw column reads the nearest wall particle, the average column
//! the (1 - r/R)^2-weighted mean over the wall and fluid particles within the radius.
struct PressureSensor {
  std::string name;
  double x, y, radius;
  long long wallParticle;  //!< the raw column's particle
  std::string face;
};

//! The pressure force on a segment of one wall face, per unit width.
struct ForceSensor {
  std::string name;
  double x0, y0, x1, y1;
  std::string face;
  std::vector<long long> wallParticles;  //!< sorted global ids of the surface-layer particles summed
  double lengthPerParticle = 0.0;        //!< the segment's length over their number [m]
};

//! A surface elevation gauge at a fixed x.
struct WaveGauge {
  std::string name;
  double x;
  bool volume = false;  //!< the volume measure (else the highest particle)
  double floor = 0.0;   //!< the floor's elevation under a volume gauge [m]
};

//! Every sensor of a case, in sensors.csv's column order.
struct SensorLayout {
  std::vector<PressureSensor> pressure;
  std::vector<ForceSensor> force;
  std::vector<WaveGauge> gauges;
  bool surgeFront = false;
  std::vector<std::string> columns;  //!< the CSV column names
  double spacing = 0.0;
  double xMin = 0.0, xMax = 0.0;  //!< the tank interior (or the walls' extent) in x: gauges, front bins
};

//! Every wall face of the geometry: the tank's, the wall polylines' segments and the obstacles'
//! edges, each with its normal into the wall.
std::vector<WallFace> wallFaces(const CaseGeometry& geometry);

//! Reads the sensor sections of the validated case and places each sensor on the initial particles
//! (global id = index). Throws CaseError naming the sensor when it is off any wall or inside one,
//! when a force segment does not lie along one wall face, a gauge is outside the tank, a radius is
//! smaller than the spacing, or two CSV columns would share a name.
SensorLayout placeSensors(const Teuchos::ParameterList& validatedCase, const CaseGeometry& geometry,
                          const std::vector<SeedParticle>& initial, const std::string& source);

//! Chooses, for each probe of the validated case, the nearest particle of the requested kind (ties:
//! lowest global id). Throws CaseError if none lies within one spacing of the point.
std::vector<Probe> chooseProbes(const Teuchos::ParameterList& validatedCase, const std::vector<SeedParticle>& particles,
                                const std::string& source);

//! The same in 3D: for each probe, the nearest particle of the requested kind to (x, y, z) (ties:
//! lowest global id), its z and particleZ filled in. Throws CaseError if none lies within one
//! spacing of the point.
std::vector<Probe> chooseProbes3D(const Teuchos::ParameterList& validatedCase,
                                  const std::vector<SeedParticle3D>& particles, const std::string& source);

}  // namespace trimps
