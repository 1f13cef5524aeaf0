//! \file GradientCorrection.hpp
//! The corrective matrix of the gradient correction GC (Khayyer & Gotoh 2011, J. Comput. Phys. 230,
//! 3093-3118; after Bonet & Lok 1999): the MPS gradient (d / n0) sum_j f_ij r_ij w / r^2 assumes the
//! neighbourhood's second moment (1 / n0) sum_j w e_ij e_ij^T equals I / d, as it does on a full
//! lattice. GC replaces d I by the inverse of the actual moment, which makes the difference form
//! exact for any linear field on any particle arrangement with at least two independent directions.
#pragma once

#include "trimps/neighbors/CellList.hpp"
#include "trimps/particles/LatticeConstants.hpp"

namespace trimps {

//! C_i = M_i^{-1}, M_i = (1/n0) sum_j w(r_ij) r_ij r_ij^T / r_ij^2 over the pressure-carrying
//! neighbours (fluid and wall, the particles the gradient sums over) within the kernel's radius, for
//! every query particle; components (xx, xy, yy). Where M_i is nearly singular (a particle with
//! neighbours along one line only: a thin jet, a splash) the inverse would amplify noise without
//! bound, so where det M_i < determinantFloor * det(I / d) the matrix falls back to the lattice's
//! C = d I, the uncorrected gradient. Dummy and non-pressure particles get d I. Returns how many
//! pressure-carrying query particles fell back.
template <int Dim>
int correctiveMatrix(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double determinantFloor,
                     const IntView& kind, const SymmetricTensorView<Dim>& correction);

//! gradient_i <- (C_i / d) gradient_i for the first correction.extent(0) particles: turns a
//! gradient written with the lattice factor d / n0 into the corrected (1 / n0) C_i sum_j ...
template <int Dim>
void applyCorrectiveMatrix(const SymmetricTensorView<Dim>& correction, const VectorView<Dim>& gradient);

}  // namespace trimps
