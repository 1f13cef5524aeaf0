//! \file DenseReference.hpp
//! An independent, dense version of the pressure Poisson system for the solver tests: the matrix
//! built straight from the operator definition in PoissonMatrix.hpp / docs/methods.md step 4 by a
//! brute-force pair loop (no cell list, no Tpetra), the isolated-cluster rule by breadth-first
//! search, Cholesky factorisation and solve, and a gather of a distributed Tpetra matrix into a
//! dense array (by particle global id) so the two can be compared entry by entry.
#pragma once

#include <Teuchos_CommHelpers.hpp>

#include <cmath>
#include <queue>
#include <vector>

#include "LatticeFixtures.hpp"
#include "trimps/operator/MpsParameters.hpp"
#include "trimps/operator/TpetraTypes.hpp"

namespace trimps::testing {

//! Row-major dense n x n matrix and right-hand side over the unknowns: the fluid and wall
//! particles numbered in particle (== global id) order. The distributed system numbers its rows its
//! own way; gatherDense and friends translate through the particle of each local row and column.
struct DenseSystem {
  int n = 0;
  std::vector<double> matrix, rhs;
  std::vector<int> particleOfUnknown, unknownOfParticle;
  std::vector<int> dirichlet;  // per particle
  long long isolatedParticles = 0, isolatedClusters = 0;
  double at(int i, int j) const { return matrix[static_cast<size_t>(i) * n + j]; }
};

//! The PPE of docs/methods.md step 4 multiplied by -1, with c = 2d / (lambda n0) of the Laplacian kernel:
//!   non-Dirichlet row i: A_ii = c sum_{j pressure-carrying, r < r_e} w_ij + rho alpha / dt^2,
//!                        A_ij = -c w_ij for non-Dirichlet j, b_i = -s_i;
//!   Dirichlet row i:     A_ii = c n0, b_i = 0 (p_i = 0).
//! Dirichlet = free surface, plus (when alpha = 0) every member of a cluster of non-Dirichlet
//! unknowns (connected by r < r_e) none of whose members has a Dirichlet neighbour.
inline DenseSystem referenceSystem(const Cloud& c, const std::vector<int>& freeSurface,
                                   const std::vector<double>& source, const MpsParameters& parameters, double dt) {
  DenseSystem s;
  const double re = parameters.laplacianKernel.radius;
  const double coupling =
      2.0 * spaceDim / (parameters.laplacianKernel.lambda * parameters.laplacianKernel.numberDensity);
  s.unknownOfParticle.assign(c.size(), -1);
  for (int i = 0; i < c.size(); ++i) {
    if (carriesPressure(c.kind[i])) {
      s.unknownOfParticle[i] = s.n++;
      s.particleOfUnknown.push_back(i);
    }
  }
  s.dirichlet.assign(c.size(), 0);
  for (int i = 0; i < c.size(); ++i) s.dirichlet[i] = carriesPressure(c.kind[i]) && freeSurface[i];

  if (!(parameters.artificialCompressibility > 0.0)) {
    std::vector<int> cluster(c.size(), -1);
    std::vector<char> grounded;
    std::vector<long long> members;
    for (int start = 0; start < c.size(); ++start) {
      if (!carriesPressure(c.kind[start]) || s.dirichlet[start] || cluster[start] >= 0) continue;
      const int id = static_cast<int>(grounded.size());
      grounded.push_back(0);
      members.push_back(0);
      std::queue<int> queue;
      queue.push(start);
      cluster[start] = id;
      while (!queue.empty()) {
        const int i = queue.front();
        queue.pop();
        ++members[id];
        forEachNeighbourBruteForce(c, i, re, [&](int j, double, double, double) {
          if (!carriesPressure(c.kind[j])) return;
          if (s.dirichlet[j]) {
            grounded[id] = 1;
          } else if (cluster[j] < 0) {
            cluster[j] = id;
            queue.push(j);
          }
        });
      }
    }
    for (size_t id = 0; id < grounded.size(); ++id) {
      if (grounded[id]) continue;
      ++s.isolatedClusters;
      s.isolatedParticles += members[id];
    }
    for (int i = 0; i < c.size(); ++i)
      if (cluster[i] >= 0 && !grounded[cluster[i]]) s.dirichlet[i] = 1;
  }

  s.matrix.assign(static_cast<size_t>(s.n) * s.n, 0.0);
  s.rhs.assign(s.n, 0.0);
  for (int u = 0; u < s.n; ++u) {
    const int i = s.particleOfUnknown[u];
    if (s.dirichlet[i]) {
      s.matrix[static_cast<size_t>(u) * s.n + u] = coupling * parameters.laplacianKernel.numberDensity;
      continue;
    }
    double diagonal = parameters.density * parameters.artificialCompressibility / (dt * dt);
    forEachNeighbourBruteForce(c, i, re, [&](int j, double, double, double r) {
      if (!carriesPressure(c.kind[j])) return;
      const double a = coupling * kernel(r, re);
      diagonal += a;
      if (!s.dirichlet[j]) s.matrix[static_cast<size_t>(u) * s.n + s.unknownOfParticle[j]] -= a;
    });
    s.matrix[static_cast<size_t>(u) * s.n + u] += diagonal;
    s.rhs[u] = -source[i];
  }
  return s;
}

//! In-place Cholesky A = L L^T of a symmetric matrix (lower triangle used); false if a pivot is not
//! positive, i.e. the matrix is not (numerically) positive definite.
inline bool cholesky(std::vector<double>& a, int n) {
  for (int j = 0; j < n; ++j) {
    double d = a[static_cast<size_t>(j) * n + j];
    for (int k = 0; k < j; ++k) d -= a[static_cast<size_t>(j) * n + k] * a[static_cast<size_t>(j) * n + k];
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d);
    a[static_cast<size_t>(j) * n + j] = l;
    for (int i = j + 1; i < n; ++i) {
      double v = a[static_cast<size_t>(i) * n + j];
      for (int k = 0; k < j; ++k) v -= a[static_cast<size_t>(i) * n + k] * a[static_cast<size_t>(j) * n + k];
      a[static_cast<size_t>(i) * n + j] = v / l;
    }
  }
  return true;
}

//! Solves L L^T x = b with the factor from cholesky().
inline std::vector<double> choleskySolve(const std::vector<double>& l, int n, std::vector<double> b) {
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < i; ++k) b[i] -= l[static_cast<size_t>(i) * n + k] * b[k];
    b[i] /= l[static_cast<size_t>(i) * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int k = i + 1; k < n; ++k) b[i] -= l[static_cast<size_t>(k) * n + i] * b[k];
    b[i] /= l[static_cast<size_t>(i) * n + i];
  }
  return b;
}

inline double norm2(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s);
}

inline std::vector<double> multiply(const DenseSystem& s, const std::vector<double>& x) {
  std::vector<double> y(s.n, 0.0);
  for (int i = 0; i < s.n; ++i)
    for (int j = 0; j < s.n; ++j) y[i] += s.at(i, j) * x[j];
  return y;
}

//! ||A^{-1}||_2 = 1 / lambda_min of an SPD matrix, estimated by power iteration on A^{-1} (with the
//! Cholesky factor). Power iteration approaches the largest eigenvalue of A^{-1} from below.
inline double inverseNorm(const std::vector<double>& l, int n, int iterations = 200) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = 1.0 + 0.01 * (i % 7);
  double estimate = 0.0;
  for (int it = 0; it < iterations; ++it) {
    const double nx = norm2(x);
    for (double& v : x) v /= nx;
    x = choleskySolve(l, n, x);
    estimate = norm2(x);
  }
  return estimate;
}

//! The particle (global id) of each local row and each local column of a distributed system:
//! what lets the tests compare it with the reference whatever global numbering the rows use.
struct UnknownParticles {
  std::vector<long long> row, column;
};

//! A distributed matrix gathered into a dense array over the reference's unknowns.
struct GatheredMatrix {
  std::vector<double> dense;       //!< n x n, row-major, indexed like DenseSystem (unknown numbers)
  std::vector<int> entriesPerRow;  //!< stored entries of each row (by unknown number)
  std::vector<int> rowCopies;      //!< how many ranks own each row (1 for a proper row map)
  long long strayEntries = 0;      //!< rows or columns that are not a pressure particle's
  double at(int n, int i, int j) const { return dense[static_cast<size_t>(i) * n + j]; }
};

//! Collective: every rank's owned rows of a distributed matrix, gathered (summed) into a dense
//! array over the unknown numbers of reference, on every rank. Rows and columns are translated to
//! particles through their local indices (particles), so this is independent of the global
//! numbering; that the global indices agree across ranks is checked separately (and by apply()).
inline GatheredMatrix gatherDense(const CrsMatrix& a, const UnknownParticles& particles, const DenseSystem& reference,
                                  const Comm& comm) {
  const int n = reference.n;
  const long long numParticles = static_cast<long long>(reference.unknownOfParticle.size());
  auto unknownOf = [&](long long g) { return g >= 0 && g < numParticles ? reference.unknownOfParticle[g] : -1; };
  GatheredMatrix out;
  std::vector<double> local(static_cast<size_t>(n) * n, 0.0);
  std::vector<int> localCount(n, 0), localCopies(n, 0);
  long long stray = 0;
  out.dense.assign(local.size(), 0.0);
  out.entriesPerRow.assign(n, 0);
  out.rowCopies.assign(n, 0);
  const size_t maxEntries = a.getNodeMaxNumRowEntries();
  CrsMatrix::nonconst_local_inds_host_view_type indices("indices", maxEntries);
  CrsMatrix::nonconst_values_host_view_type values("values", maxEntries);
  const size_t numRows = a.getRowMap()->getNodeNumElements();
  if (numRows != particles.row.size() || a.getColMap()->getNodeNumElements() != particles.column.size()) {
    stray = 1;  // the bookkeeping does not describe this matrix
  } else {
    for (size_t row = 0; row < numRows; ++row) {
      const int u = unknownOf(particles.row[row]);
      size_t count = 0;
      a.getLocalRowCopy(static_cast<LocalOrdinal>(row), indices, values, count);
      if (u < 0) {
        stray += static_cast<long long>(count);
        continue;
      }
      localCount[u] += static_cast<int>(count);
      ++localCopies[u];
      for (size_t k = 0; k < count; ++k) {
        const int v = unknownOf(particles.column[indices(k)]);
        if (v < 0) ++stray;
        else local[static_cast<size_t>(u) * n + v] += values(k);
      }
    }
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(), out.dense.data());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, n, localCount.data(), out.entriesPerRow.data());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, n, localCopies.data(), out.rowCopies.data());
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 1, &stray, &out.strayEntries);
  return out;
}

//! A vector on map (local row k = particle particles.row[k]) holding the reference-ordered values
//! (replicated on every rank).
inline Teuchos::RCP<Vector> distribute(const Teuchos::RCP<const Map>& map, const UnknownParticles& particles,
                                       const DenseSystem& reference, const std::vector<double>& values) {
  auto v = Teuchos::rcp(new Vector(map));
  auto h = v->getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t k = 0; k < map->getNodeNumElements(); ++k)
    h(k, 0) = values[reference.unknownOfParticle[particles.row[k]]];
  return v;
}

//! Collective: a distributed vector (local row k = particle particles.row[k]) gathered into the
//! reference's unknown order on every rank.
inline std::vector<double> gatherVector(const Vector& v, const UnknownParticles& particles,
                                        const DenseSystem& reference, const Comm& comm) {
  std::vector<double> local(reference.n, 0.0), global(reference.n, 0.0);
  auto h = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t k = 0; k < v.getMap()->getNodeNumElements(); ++k)
    local[reference.unknownOfParticle[particles.row[k]]] += h(k, 0);
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, reference.n, local.data(), global.data());
  return global;
}

}  // namespace trimps::testing
