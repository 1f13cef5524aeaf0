//! \file PressureGradient.cpp
#include "trimps/operator/PressureGradient.hpp"

#include <limits>

#include "trimps/distribution/Collective.hpp"
#include "trimps/operator/GradientCorrection.hpp"

#include "trimps/particles/WeightFunction.hpp"

namespace trimps {

template <int Dim>
void pressureMinimum(const CellList<Dim>& neighbors, double radius, const ScalarView& pressure, const IntView& kind,
                     const ScalarView& minimum) {
  Kokkos::parallel_for(
      "trimps::PressureMinimum", RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        double lowest = pressure(i);  // eq. (3): over i and J_i = {j : w(r_ij) != 0}
        neighbors.forEachNeighbor(i, radius, [&](int j, const auto&, double) {
          if (carriesPressure(kind(j)) && pressure(j) < lowest) lowest = pressure(j);
        });
        minimum(i) = lowest;
      });
}

void pressureGlobalMinimum(const ScalarView& pressure, const IntView& kind, const ScalarView& minimum) {
  double lowest = 0.0;
  Kokkos::parallel_reduce(
      "trimps::PressureGlobalMinimum", RangePolicy(0, pressure.extent(0)),
      KOKKOS_LAMBDA(const int i, double& m) {
        if (carriesPressure(kind(i)) && pressure(i) < m) m = pressure(i);
      },
      Kokkos::Min<double>(lowest));
  Kokkos::deep_copy(minimum, lowest);
}

namespace {

// <grad p>_i = (d / n0) sum_j P_ij w(r_ij) r_ij / r^2 over the pressure-carrying neighbours; the three
// forms differ only in the pair term P_ij = pairTerm(i, j).
template <int Dim, class PairTerm>
void sumPairTerms(const char* label, const CellList<Dim>& neighbors, const LatticeConstants& kernel,
                  const IntView& kind, const VectorView<Dim>& gradient, PairTerm pairTerm) {
  const double radius = kernel.radius;
  const double coefficient = Dim / kernel.numberDensity;
  Kokkos::parallel_for(
      label, RangePolicy(0, neighbors.size()), KOKKOS_LAMBDA(const int i) {
        SpaceVector<Dim> g = SpaceVector<Dim>::zero();
        if (carriesPressure(kind(i))) {
          neighbors.forEachNeighbor(i, radius, [&](int j, const SpaceVector<Dim>& rij, double r) {
            if (!carriesPressure(kind(j))) return;
            const double term = pairTerm(i, j) * weight(r, radius) / (r * r);
            for (int d = 0; d < Dim; ++d) g[d] += term * rij[d];
          });
        }
        for (int d = 0; d < Dim; ++d) gradient(i, d) = coefficient * g[d];
      });
}

}  // namespace

template <int Dim>
void pressureGradientMPS(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const ScalarView& pressure,
                         const ScalarView& minimum, const IntView& kind, const VectorView<Dim>& gradient) {
  sumPairTerms(
      "trimps::PressureGradientMPS", neighbors, kernel, kind, gradient,
      KOKKOS_LAMBDA(int i, int j) { return pressure(j) - minimum(i); });  // eq. (2)
}

template <int Dim>
void pressureGradientCMPS(const CellList<Dim>& neighbors, const LatticeConstants& kernel, const ScalarView& pressure,
                          const ScalarView& minimum, const IntView& kind, const VectorView<Dim>& gradient) {
  sumPairTerms(
      "trimps::PressureGradientCMPS", neighbors, kernel, kind, gradient, KOKKOS_LAMBDA(int i, int j) {
        return (pressure(i) + pressure(j)) - (minimum(i) + minimum(j));  // eq. (9)
      });
}

template <int Dim>
void pressureGradientDifference(const CellList<Dim>& neighbors, const LatticeConstants& kernel,
                                const ScalarView& pressure, const IntView& kind, const VectorView<Dim>& gradient) {
  sumPairTerms(
      "trimps::PressureGradientDifference", neighbors, kernel, kind, gradient,
      KOKKOS_LAMBDA(int i, int j) { return pressure(j) - pressure(i); });
}

template <int Dim>
void pressureGradient(GradientModel model, CmpsMinimum cmpsMinimum, const CellList<Dim>& neighbors,
                      const LatticeConstants& kernel, bool clampNegative, const ScalarView& pressure,
                      const IntView& kind, const ScalarView& work, const ScalarView& minimum,
                      const VectorView<Dim>& gradient, const Halo* halo, const SymmetricTensorView<Dim>& correction) {
  Kokkos::parallel_for(
      "trimps::PressureForGradient", RangePolicy(0, pressure.extent(0)),
      KOKKOS_LAMBDA(const int i) { work(i) = (clampNegative && pressure(i) < 0.0) ? 0.0 : pressure(i); });
  if (model == GradientModel::Difference) {
    pressureGradientDifference(neighbors, kernel, work, kind, gradient);
  } else if (model == GradientModel::CMPS && cmpsMinimum == CmpsMinimum::Global) {
    pressureGlobalMinimum(work, kind, minimum);
    if (halo != nullptr) {
      double lowest = std::numeric_limits<double>::infinity();  // a rank may hold no particle
      if (minimum.extent(0) > 0) Kokkos::deep_copy(lowest, Kokkos::subview(minimum, 0));
      Kokkos::deep_copy(minimum, globalMinimum(*halo->comm(), lowest));
    }
  } else {
    pressureMinimum(neighbors, kernel.radius, work, kind, minimum);
    if (halo != nullptr && model == GradientModel::CMPS) halo->refresh(minimum);
  }
  if (model == GradientModel::MPS) {
    pressureGradientMPS(neighbors, kernel, work, minimum, kind, gradient);
  } else if (model == GradientModel::CMPS) {
    pressureGradientCMPS(neighbors, kernel, work, minimum, kind, gradient);
  }
  if (correction.extent(0) > 0) applyCorrectiveMatrix(correction, gradient);
}

// Both dimensions.
template void pressureMinimum(const CellList<2>& neighbors, double radius, const ScalarView& pressure,
                              const IntView& kind, const ScalarView& minimum);
template void pressureGradientMPS(const CellList<2>& neighbors, const LatticeConstants& kernel,
                                  const ScalarView& pressure, const ScalarView& minimum, const IntView& kind,
                                  const VectorView<2>& gradient);
template void pressureGradientCMPS(const CellList<2>& neighbors, const LatticeConstants& kernel,
                                   const ScalarView& pressure, const ScalarView& minimum, const IntView& kind,
                                   const VectorView<2>& gradient);
template void pressureGradientDifference(const CellList<2>& neighbors, const LatticeConstants& kernel,
                                         const ScalarView& pressure, const IntView& kind,
                                         const VectorView<2>& gradient);
template void pressureGradient(GradientModel model, CmpsMinimum cmpsMinimum, const CellList<2>& neighbors,
                               const LatticeConstants& kernel, bool clampNegative, const ScalarView& pressure,
                               const IntView& kind, const ScalarView& work, const ScalarView& minimum,
                               const VectorView<2>& gradient, const Halo* halo,
                               const SymmetricTensorView<2>& correction);
template void pressureMinimum(const CellList<3>& neighbors, double radius, const ScalarView& pressure,
                              const IntView& kind, const ScalarView& minimum);
template void pressureGradientMPS(const CellList<3>& neighbors, const LatticeConstants& kernel,
                                  const ScalarView& pressure, const ScalarView& minimum, const IntView& kind,
                                  const VectorView<3>& gradient);
template void pressureGradientCMPS(const CellList<3>& neighbors, const LatticeConstants& kernel,
                                   const ScalarView& pressure, const ScalarView& minimum, const IntView& kind,
                                   const VectorView<3>& gradient);
template void pressureGradientDifference(const CellList<3>& neighbors, const LatticeConstants& kernel,
                                         const ScalarView& pressure, const IntView& kind,
                                         const VectorView<3>& gradient);
template void pressureGradient(GradientModel model, CmpsMinimum cmpsMinimum, const CellList<3>& neighbors,
                               const LatticeConstants& kernel, bool clampNegative, const ScalarView& pressure,
                               const IntView& kind, const ScalarView& work, const ScalarView& minimum,
                               const VectorView<3>& gradient, const Halo* halo,
                               const SymmetricTensorView<3>& correction);

}  // namespace trimps
