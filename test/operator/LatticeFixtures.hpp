//! \file LatticeFixtures.hpp
//! Small helpers for the operator and solver tests: particle clouds built on the host (square
//! lattices, jitter, a hand-built tank), conversion to and from Kokkos views, and a brute-force
//! neighbour loop that the tests use to compute expected values independently of the cell list.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "trimps/neighbors/CellList.hpp"
#include "trimps/particles/ParticleSet.hpp"
#include "trimps/particles/Types.hpp"

namespace trimps::testing {

//! The clouds here are 2D (a Cloud holds x and y).
constexpr int spaceDim = 2;

constexpr int kFluid = kindCode(ParticleKind::Fluid);
constexpr int kWall = kindCode(ParticleKind::Wall);
constexpr int kDummy = kindCode(ParticleKind::Dummy);

//! A particle cloud on the host: positions, velocities, kinds.
struct Cloud {
  std::vector<double> x, y, u, v;
  std::vector<int> kind;

  int size() const { return static_cast<int>(x.size()); }

  int add(double px, double py, int k, double pu = 0.0, double pv = 0.0) {
    x.push_back(px);
    y.push_back(py);
    u.push_back(pu);
    v.push_back(pv);
    kind.push_back(k);
    return size() - 1;
  }

  //! nx by ny lattice points (x0 + a l0, y0 + b l0), row by row (a fastest).
  void addBlock(int nx, int ny, double l0, double x0, double y0, int k) {
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a) add(x0 + a * l0, y0 + b * l0, k);
  }

  //! Moves every particle by an independent uniform offset in [-amplitude, amplitude]^2.
  void jitter(double amplitude, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-amplitude, amplitude);
    for (int i = 0; i < size(); ++i) {
      x[i] += d(rng);
      y[i] += d(rng);
    }
  }

  //! Index of the particle closest to (px, py).
  int nearest(double px, double py) const {
    int best = 0;
    double bestDistance = INFINITY;
    for (int i = 0; i < size(); ++i) {
      const double d = std::hypot(x[i] - px, y[i] - py);
      if (d < bestDistance) {
        bestDistance = d;
        best = i;
      }
    }
    return best;
  }

  double distance(int i, int j) const { return std::hypot(x[j] - x[i], y[j] - y[i]); }
};

//! The hand-built tank of the solver tests (indices in units of l0 from the fluid's lower left):
//! fluid at 0 <= a < width, 0 <= b < depth; two wall layers (a = -2, -1 and a = width, width + 1
//! for 0 <= b < depth + wallAbove; b = -2, -1 under the whole fluid and side walls); two dummy
//! layers outside the walls (a = -4, -3 and width + 2, width + 3; b = -4, -3), corners included.
inline Cloud tank(int width, int depth, int wallAbove, double l0) {
  Cloud c;
  for (int b = -4; b < depth + wallAbove; ++b) {
    for (int a = -4; a < width + 4; ++a) {
      const bool dummy = a < -2 || a > width + 1 || b < -2;
      const bool wall = !dummy && (a < 0 || a >= width || b < 0);
      const bool fluid = !dummy && !wall && b < depth;
      if (dummy) c.add(a * l0, b * l0, kDummy);
      else if (wall) c.add(a * l0, b * l0, kWall);
      else if (fluid) c.add(a * l0, b * l0, kFluid);
    }
  }
  return c;
}

//! A particle set holding the cloud (positions, velocities, kinds; other fields zero).
inline ParticleSet<2> toParticles(const Cloud& c) {
  ParticleSet<2> p(c.size());
  auto position = Kokkos::create_mirror_view(p.position);
  auto velocity = Kokkos::create_mirror_view(p.velocity);
  auto kind = Kokkos::create_mirror_view(p.kind);
  auto id = Kokkos::create_mirror_view(p.globalId);
  for (int i = 0; i < c.size(); ++i) {
    position(i, 0) = c.x[i];
    position(i, 1) = c.y[i];
    velocity(i, 0) = c.u[i];
    velocity(i, 1) = c.v[i];
    kind(i) = c.kind[i];
    id(i) = i;
  }
  Kokkos::deep_copy(p.position, position);
  Kokkos::deep_copy(p.velocity, velocity);
  Kokkos::deep_copy(p.kind, kind);
  Kokkos::deep_copy(p.globalId, id);
  return p;
}

inline ScalarView toView(const std::vector<double>& values) {
  ScalarView v("field", values.size());
  auto h = Kokkos::create_mirror_view(v);
  for (size_t i = 0; i < values.size(); ++i) h(i) = values[i];
  Kokkos::deep_copy(v, h);
  return v;
}

inline IntView toView(const std::vector<int>& values) {
  IntView v("flags", values.size());
  auto h = Kokkos::create_mirror_view(v);
  for (size_t i = 0; i < values.size(); ++i) h(i) = values[i];
  Kokkos::deep_copy(v, h);
  return v;
}

inline std::vector<double> toHost(const ScalarView& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<double>(h.data(), h.data() + h.extent(0));
}

inline std::vector<int> toHost(const IntView& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  return std::vector<int>(h.data(), h.data() + h.extent(0));
}

struct Vec2 {
  double x, y;
};

inline std::vector<Vec2> toHost(const VectorView<2>& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<Vec2> out(h.extent(0));
  for (size_t i = 0; i < out.size(); ++i) out[i] = {h(i, 0), h(i, 1)};
  return out;
}

inline VectorView<2> toView(const std::vector<Vec2>& values) {
  VectorView<2> v("vectors", values.size());
  auto h = Kokkos::create_mirror_view(v);
  for (size_t i = 0; i < values.size(); ++i) {
    h(i, 0) = values[i].x;
    h(i, 1) = values[i].y;
  }
  Kokkos::deep_copy(v, h);
  return v;
}

//! Calls f(j, dx, dy, r) for every j != i with 0 < r < radius, by brute force over the cloud:
//! the tests' own neighbour search, independent of CellList.
template <class F>
void forEachNeighbourBruteForce(const Cloud& c, int i, double radius, F&& f) {
  for (int j = 0; j < c.size(); ++j) {
    if (j == i) continue;
    const double dx = c.x[j] - c.x[i], dy = c.y[j] - c.y[i];
    const double r = std::sqrt(dx * dx + dy * dy);
    if (r > 0.0 && r < radius) f(j, dx, dy, r);
  }
}

//! The MPS kernel written out again for the tests' brute-force sums (docs/methods.md eq. 15).
inline double kernel(double r, double re) { return (r > 0.0 && r < re) ? re / r - 1.0 : 0.0; }

}  // namespace trimps::testing
