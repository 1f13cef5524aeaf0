//! \file NumberDensity.hpp
//! Particle number density (eq. 13) and free-surface detection.
#pragma once

#include "trimps/neighbors/CellList.hpp"
#include "trimps/particles/LatticeConstants.hpp"

namespace trimps {

//! n_i = sum_{j != i} w(r_ij) over every particle (fluid, wall and dummy), eq. (13).
template <int Dim>
void computeNumberDensity(const CellList<Dim>& neighbors, double radius, const ScalarView& numberDensity);

//! freeSurface_i = 1 for fluid and wall particles with n*_i < beta n0 (step 3 of the step); they
//! get the Dirichlet condition p = 0. Dummy particles are never flagged (they have no unknown).
//! Returns the number of flagged particles.
int detectFreeSurface(const ScalarView& numberDensity, const IntView& kind, double referenceNumberDensity,
                      double threshold, const IntView& freeSurface);

//! The values of ParticleSet::freeSurface: not on the surface, on it with p = 0 (Dirichlet), on it
//! with the space potential of its empty side (the PPE solves its pressure).
constexpr int surfaceInterior = 0, surfaceDirichlet = 1, surfaceSpacePotential = 2;

//! The space potential particles of Tsuruta, Khayyer & Gotoh (2015, Int. J. Comput. Fluid Dyn. 29,
//! 100-119), in the form TriMPS uses: a surface particle whose neighbourhood is one-sided keeps its
//! PPE unknown, and the empty side is filled with virtual particles at the pressure that vanishes at
//! the free surface itself, half a spacing beyond the outermost particle centres (PoissonMatrix.hpp
//! has the row). Without them, p = 0 sits on the particle centres and the pressure of still water
//! reads rho g l0 / 2 low everywhere. Marks the surfaceDirichlet particles whose auxiliary vector
//! (auxiliaryVector, below) reaches asymmetryThreshold x F_flat as surfaceSpacePotential; a particle
//! without a one-sided neighbourhood (a lone drop, the middle of a thin jet) has no empty side to
//! speak of and keeps p = 0. Returns the number marked.
template <int Dim>
int markSpacePotential(const VectorView<Dim>& asymmetry, const LatticeConstants& kernel, double asymmetryThreshold,
                       const IntView& freeSurface);

//! The auxiliary vector F_i = (1/n0) sum_j w(r_ij) r_ij / r_ij over every neighbour (all kinds, as
//! in n) within the kernel's radius: zero inside a full neighbourhood, pointing into the fluid where
//! the neighbourhood is one-sided (the free-surface test of Khayyer, Gotoh & Shao 2009; its
//! opposite is the outward normal the shifting uses).
template <int Dim>
void auxiliaryVector(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const VectorView<Dim>& asymmetry);

//! The surface test that does not flag interior rows: a fluid or wall particle is on the surface
//! when n*_i < beta n0 and either |F_i| >= asymmetryThreshold x F_flat (F_flat: |F| on the top row
//! of a flat lattice, LatticeConstants::flatSurfaceAsymmetry) or n*_i < thinFilmThreshold n0 (a film
//! or splash too thin to be one-sided). With r_e = 3.1 l0 the number density alone flags the top two
//! rows of still water (0.64 n0 and 0.92 n0); |F| is 1.00 and 0.25 of F_flat there, so a threshold
//! of 0.5 flags the top row only. Returns the number of flagged particles.
template <int Dim>
int detectFreeSurfaceByAsymmetry(const ScalarView& numberDensity, const VectorView<Dim>& asymmetry, const IntView& kind,
                                 const LatticeConstants& kernel, double threshold, double asymmetryThreshold,
                                 double thinFilmThreshold, const IntView& freeSurface);

}  // namespace trimps
