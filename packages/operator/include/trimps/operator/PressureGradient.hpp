//! \file PressureGradient.hpp
//! Pressure gradient models: standard MPS (docs/methods.md eqs. 2-3) and CMPS (eq. 9).
//! Only pressure-carrying neighbours (fluid, wall) take part; dummy particles have no pressure.
#pragma once

#include "trimps/distribution/Halo.hpp"
#include "trimps/neighbors/CellList.hpp"
#include "trimps/operator/MpsParameters.hpp"

namespace trimps {

//! p_hat_i = min of p over i and its pressure-carrying neighbours within the radius (eq. 3).
template <int Dim>
void pressureMinimum(const CellList<Dim>& neighbors, double radius, const ScalarView& pressure, const IntView& kind,
                     const ScalarView& minimum);

//! p_hat_i = min of p over every pressure-carrying particle, the same for all i.
void pressureGlobalMinimum(const ScalarView& pressure, const IntView& kind, const ScalarView& minimum);

//! Standard MPS: <grad p>_i = (d/n0) sum_j (p_j - p_hat_i) r_ij w / r^2 (eq. 2). Always repulsive,
//! not antisymmetric. Written for fluid and wall particles (only fluid ones move); zero for dummies.
template <int Dim>
void pressureGradientMPS(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const ScalarView& pressure,
                         const ScalarView& minimum, const IntView& kind, const VectorView<Dim>& gradient);

//! CMPS: <grad p>_i = (d/n0) sum_j [(p_i + p_j) - (p_hat_i + p_hat_j)] r_ij w / r^2 (eq. 9).
//! The pair term is antisymmetric in (i, j), so the total pressure force vanishes. Written for
//! fluid and wall particles (the wall values are the reaction on the boundary); zero for dummies.
template <int Dim>
void pressureGradientCMPS(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const ScalarView& pressure,
                          const ScalarView& minimum, const IntView& kind, const VectorView<Dim>& gradient);

//! Difference form: <grad p>_i = (d/n0) sum_j (p_j - p_i) r_ij w / r^2. Exact for a linear field
//! on a full lattice, and on any arrangement once corrected (GradientCorrection.hpp).
template <int Dim>
void pressureGradientDifference(const CellList<Dim>& neighbors, const LatticeConstants& kernel,
                                const ScalarView& pressure, const IntView& kind, const VectorView<Dim>& gradient);

//! The gradient of the chosen model, from the solved pressure: clamps negative pressures to zero
//! first when clamp is set (standard MPS practice; docs/methods.md step 5), then p_hat (the neighbourhood
//! minimum for MPS; for CMPS the one cmpsMinimum selects), then the gradient.
//! work must have the particle count; it receives the pressure used (clamped or not).
//! pressure must be current on ghosts too. With a halo (distributed particles), the global minimum
//! is reduced over all ranks, and the neighbourhood minimum of CMPS, which eq. (9) reads at the
//! neighbour j, is refreshed on the ghosts; without one, every particle is taken to be local.
//! With a non-empty correction (correctiveMatrix of the same neighbours), the gradient of the
//! first correction.extent(0) particles is corrected (GC); the Difference form needs no p_hat.
template <int Dim>
void pressureGradient(GradientModel model, CmpsMinimum cmpsMinimum, const CellList<Dim>& neighbors,
                      const LatticeConstants& kernel, bool clampNegative, const ScalarView& pressure,
                      const IntView& kind, const ScalarView& work, const ScalarView& minimum,
                      const VectorView<Dim>& gradient, const Halo* halo = nullptr,
                      const SymmetricTensorView<Dim>& correction = SymmetricTensorView<Dim>());

}  // namespace trimps
