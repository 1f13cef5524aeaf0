//! \file Types.hpp
//! Kokkos type aliases and the particle kinds shared by every TriMPS layer.
//! One place for each fact: the execution and memory spaces, the dimensions and the view types.
#pragma once

#include <Kokkos_Core.hpp>

namespace trimps {

// The space dimension: every particle field, neighbour list and operator is a template on Dim,
// compiled for 2 and 3 (explicit instantiations in each layer's sources). The vertical axis is
// the last one: y in 2D, z in 3D.

using ExecutionSpace = Kokkos::DefaultExecutionSpace;
using MemorySpace = ExecutionSpace::memory_space;
using RangePolicy = Kokkos::RangePolicy<ExecutionSpace>;

using ScalarView = Kokkos::View<double*, MemorySpace>;
//! One vector of Dim components per particle.
template <int Dim>
using VectorView = Kokkos::View<double* [Dim], MemorySpace>;

//! Number of independent components of a symmetric Dim x Dim tensor: 3 in 2D, 6 in 3D.
template <int Dim>
constexpr int symmetricComponents = Dim*(Dim + 1) / 2;
//! A symmetric Dim x Dim tensor per particle. 2D: xx, xy, yy; 3D: xx, xy, xz, yy, yz, zz (the
//! upper triangle row by row, symmetricIndex).
template <int Dim>
using SymmetricTensorView = Kokkos::View<double * [symmetricComponents<Dim>], MemorySpace>;

//! The column of component (a, b) of a symmetric tensor in SymmetricTensorView, a, b < Dim.
template <int Dim>
KOKKOS_INLINE_FUNCTION constexpr int symmetricIndex(int a, int b) {
  const int row = a < b ? a : b, column = a < b ? b : a;
  return row * Dim - row * (row - 1) / 2 + (column - row);
}

//! A small vector of Dim components in a kernel: a pair's displacement r_ij, a sum over neighbours.
template <int Dim>
struct SpaceVector {
  double component[Dim];
  KOKKOS_INLINE_FUNCTION double& operator[](int d) { return component[d]; }
  KOKKOS_INLINE_FUNCTION double operator[](int d) const { return component[d]; }
  //! All components zero.
  KOKKOS_INLINE_FUNCTION static SpaceVector zero() {
    SpaceVector v{};
    for (int d = 0; d < Dim; ++d) v.component[d] = 0.0;
    return v;
  }
};

//! |v|^2, summed x first: in 2D exactly dx * dx + dy * dy.
template <int Dim>
KOKKOS_INLINE_FUNCTION double squaredNorm(const SpaceVector<Dim>& v) {
  double sum = v[0] * v[0];
  for (int d = 1; d < Dim; ++d) sum += v[d] * v[d];
  return sum;
}

//! Row i of a vector field as a SpaceVector.
template <int Dim>
KOKKOS_INLINE_FUNCTION SpaceVector<Dim> vectorAt(const VectorView<Dim>& field, int i) {
  SpaceVector<Dim> v;
  for (int d = 0; d < Dim; ++d) v[d] = field(i, d);
  return v;
}

using IntView = Kokkos::View<int*, MemorySpace>;
using GlobalIdView = Kokkos::View<long long*, MemorySpace>;

//! What a particle is. Fluid particles move; wall particles carry pressure (they are PPE unknowns)
//! but move only with a prescribed boundary; dummy particles fill the layers behind the walls so that
//! wall and fluid particles near the boundary see a complete neighbourhood in the number density.
enum class ParticleKind : int { Fluid = 0, Wall = 1, Dummy = 2 };

KOKKOS_INLINE_FUNCTION constexpr int kindCode(ParticleKind k) { return static_cast<int>(k); }

//! Fluid and wall particles have a pressure unknown; dummy particles do not.
KOKKOS_INLINE_FUNCTION constexpr bool carriesPressure(int kind) {
  return kind == kindCode(ParticleKind::Fluid) || kind == kindCode(ParticleKind::Wall);
}

KOKKOS_INLINE_FUNCTION constexpr bool isFluid(int kind) { return kind == kindCode(ParticleKind::Fluid); }

}  // namespace trimps
