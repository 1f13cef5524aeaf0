//! \file Laplacian.hpp
//! The MPS Laplacian model <lap phi>_i = (2d / (lambda n0)) sum_j (phi_j - phi_i) w(r_ij)
//! (docs/methods.md, Operators), for a scalar field and, as the viscous term, for the velocity.
#pragma once

#include "trimps/neighbors/CellList.hpp"
#include "trimps/particles/LatticeConstants.hpp"

namespace trimps {

//! Laplacian of a scalar field over all neighbours.
template <int Dim>
void laplacianOfScalar(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const ScalarView& field,
                       const ScalarView& laplacian);

//! nu <lap u>_i for fluid particles (zero elsewhere). Wall and dummy particles take part with
//! their own velocity (zero for fixed walls), which is the no-slip condition of standard MPS.
template <int Dim>
void viscousAcceleration(const CellList<Dim>& neighbors, const LatticeConstants& kernel, double kinematicViscosity,
                         const VectorView<Dim>& velocity, const IntView& kind, const VectorView<Dim>& acceleration);

}  // namespace trimps
