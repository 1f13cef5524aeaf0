//! \file MpsParameters.hpp
//! The numerical constants the MPS operators need, gathered once from the case: lattice constants
//! per radius of influence, density, and the method's components (chosen once, not tested in kernels).
#pragma once

#include <string>

#include "trimps/particles/LatticeConstants.hpp"

namespace trimps {

//! The pair term of the pressure gradient:
//! MPS: p_j - p_hat_i (eqs. 2-3), always repulsive, not antisymmetric;
//! CMPS: (p_i + p_j) - (p_hat_i + p_hat_j) (eq. 9), antisymmetric, so momentum is conserved;
//! Difference: p_j - p_i, the first-order form: with the gradient correction it is exact for a
//! linear pressure on any particle arrangement, and it carries no background pressure, so it
//! neither stiffens the particle lattice nor keeps particles apart (a stabilizer must).
enum class GradientModel { MPS, CMPS, Difference };

//! The minimum pressure p_hat subtracted in the CMPS pair term (eq. 9).
//! Neighbourhood: p_hat_i = min over i and its neighbours (eq. 3), exactly as printed. For a linear
//! pressure field on a regular lattice this makes every interior pair term equal, so the CMPS
//! gradient vanishes there and cannot hold a hydrostatic column (pinned by a test).
//! Global: one minimum over all pressure-carrying particles (0 once negative pressures are clamped and
//! a free surface exists). The pair term stays symmetric (momentum is conserved) and repulsive,
//! and the gradient of a linear field is exact on a lattice.
enum class CmpsMinimum { Neighbourhood, Global };

//! PPE source: MPS number-density deviation (eq. 4), or the higher-order source HS (eq. 17 with
//! the sign derived in docs/methods.md); either with the optional mixed term (+ gamma MPS source).
enum class SourceModel { MPS, HigherOrder };

//! The PPE Laplacian: the standard MPS model (2d / (lambda n0)) sum (p_j - p_i) w, or the
//! higher-order Laplacian HL of Khayyer & Gotoh (2010): (c / n0) sum (p_j - p_i) r_e / r^3.
enum class LaplacianModel { Standard, HigherOrder };

//! What keeps particles from coming too close: the collision model (Koshizuka et al. 1998),
//! dynamic stabilization (after Tsuruta, Khayyer & Gotoh 2013) or nothing.
enum class ParticleStabilizer { None, Collision, Dynamic };

//! Which fluid and wall particles get the Dirichlet condition p = 0:
//! NumberDensity: n* < beta n0 (the CMPS-HS paper's test; with r_e = 3.1 l0 it flags the top two rows);
//! Asymmetry: n* < beta n0 and, in addition, a one-sided neighbourhood (the auxiliary vector
//! |sum_j w e_ij| / n0 at least a fraction of its value on a flat surface) or n* below the thin-film
//! level: only the outermost row of a resolved surface.
enum class SurfaceDetection { NumberDensity, Asymmetry };

//! The components of a method. The presets are the CMPS-HS paper's three (MPS = MPS source + MPS gradient;
//! CMPS = MPS source + CMPS gradient; CMPS-HS = HS source + CMPS gradient, all with the standard
//! Laplacian and collisions) and `enhanced` (docs/methods.md says which components and why); a
//! case may switch any component of any preset.
struct Method {
  std::string name;
  GradientModel gradient = GradientModel::CMPS;
  SourceModel source = SourceModel::HigherOrder;
  bool gradientCorrection = false;  //!< GC: the corrective matrix of Khayyer & Gotoh (2011)
  bool errorCompensation = false;   //!< ECS: the error-compensating source of Khayyer & Gotoh (2011)
  LaplacianModel laplacian = LaplacianModel::Standard;
  ParticleStabilizer stabilizer = ParticleStabilizer::Collision;
  SurfaceDetection surfaceDetection = SurfaceDetection::NumberDensity;
  bool spacePotential = false;  //!< SPP: surface particles keep their unknown, p = 0 half a spacing out
  bool shifting = false;        //!< particle shifting, tangential at the free surface (Khayyer et al. 2017)
  //! Wall particles get the divergence (HS) source only: no MPS, mixed or ECS term. Those read the
  //! number density as compression, but a wall particle's number density measures how much of its
  //! neighbourhood is wall or dry: a dry wall's second layer, short of the fluid rows, read as
  //! expanding and pulled the wall to -1.4 kPa in the Buchner dam break (docs/dam_break.md).
  bool wallDivergenceSource = false;
};

//! Parses "MPS", "CMPS", "CMPS-HS" or "enhanced"; throws std::invalid_argument otherwise.
Method methodFromName(const std::string& name);

//! Everything the operator kernels need besides the particles.
struct MpsParameters {
  double spacing = 0.0;                           //!< l0 [m]
  double density = 1000.0;                        //!< rho [kg/m^3]
  LatticeConstants numberDensityKernel;           //!< r_e, n0, lambda for number density, free surface, HS source
  LatticeConstants gradientKernel;                //!< r_e, n0 for the pressure gradient
  LatticeConstants laplacianKernel;               //!< r_e, n0, lambda for the PPE Laplacian and viscosity
  double freeSurfaceThreshold = 0.97;             //!< beta: n* < beta n0 marks a free-surface particle
  double surfaceAsymmetryThreshold = 0.5;         //!< Asymmetry detection: |F| / F_flat at or above this
  double thinFilmThreshold = 0.85;                //!< Asymmetry detection: n* < this n0 is surface whatever |F|
  double mixedSourceCoefficient = 0.0;            //!< gamma: HS source + gamma * MPS source (0 = pure)
  double artificialCompressibility = 0.0;         //!< alpha [1/Pa]: PPE gets -(rho/dt^2) alpha p_i
  double higherOrderLaplacianCoefficient = 2.0;   //!< c of HL (the paper prints 3 in 2D, see docs)
  bool clampNegativePressure = true;              //!< clamp p < 0 to 0 before the gradient
  CmpsMinimum cmpsMinimum = CmpsMinimum::Global;  //!< p_hat of the CMPS gradient
  double correctionDeterminantFloor = 0.1;        //!< GC: det M_i below this x det M_lattice falls back to M_lattice
  double collisionDistance = 0.5;                 //!< alpha_c: collisions act closer than alpha_c l0
  double restitution = 0.2;                       //!< e: coefficient of restitution of the collision model
  double stabilizationDistance = 0.8;             //!< DS: pairs closer than this x l0 are pushed apart to it
  double shiftingCoefficient = 2.0;               //!< A of the shifting diffusion D = A l0 |u| dt
  double shiftingLimit = 0.1;                     //!< largest shift in one step, x l0

  //! The largest radius any operator queries: the cell size of the neighbour list.
  double largestRadius() const;
};

}  // namespace trimps
