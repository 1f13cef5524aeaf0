//! \file CellListTest.cpp
//! CellList<2>::forEachNeighbor against an independent O(N^2) search: the same neighbours, each
//! exactly once, with the same (dx, dy, r); a deterministic order; the documented failures.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "trimps/neighbors/CellList.hpp"

namespace {

using trimps::CellList;
using trimps::VectorView;

struct Point {
  double x, y;
};

struct Hit {
  int j;
  double dx, dy, r;
  bool operator<(const Hit& o) const { return j < o.j; }
};

VectorView<2> toView(const std::vector<Point>& points) {
  VectorView<2> v("positions", points.size());
  auto h = Kokkos::create_mirror_view(v);
  for (size_t i = 0; i < points.size(); ++i) {
    h(i, 0) = points[i].x;
    h(i, 1) = points[i].y;
  }
  Kokkos::deep_copy(v, h);
  return v;
}

// What the cell list reports for particle i, in the order it reports it.
std::vector<Hit> cellListNeighbours(const CellList<2>& list, int i, double radius) {
  std::vector<Hit> hits;
  list.forEachNeighbor(i, radius, [&](int j, const auto& rij, double r) { hits.push_back({j, rij[0], rij[1], r}); });
  return hits;
}

// The definition in CellList.hpp, by brute force: every j != i with 0 < |r_j - r_i| < radius,
// (dx, dy) = r_j - r_i. The pair distance is formed the same way (dx*dx + dy*dy, then sqrt), so an
// exact comparison is fair: IEEE arithmetic gives the same bits for the same operations, and a
// borderline pair (r within an ulp of the radius) is classified identically.
std::vector<Hit> bruteForceNeighbours(const std::vector<Point>& p, int i, double radius) {
  std::vector<Hit> hits;
  for (int j = 0; j < static_cast<int>(p.size()); ++j) {
    if (j == i) continue;
    const double dx = p[j].x - p[i].x, dy = p[j].y - p[i].y;
    const double r2 = dx * dx + dy * dy;
    if (r2 > 0.0 && r2 < radius * radius) hits.push_back({j, dx, dy, std::sqrt(r2)});
  }
  return hits;
}

// Random particles in a box plus the awkward ones: particles exactly on cell edges (the box origin
// plus integer multiples of the cell size, where the cell coordinate floor((x - x0)/h) is decided
// by rounding), on the four sides and corners of the bounding box, a row of particles on one
// horizontal edge at several distances, and pairs at exactly one cell size from each other.
std::vector<Point> awkwardCloud(double h, double x0, double y0, int cells, unsigned seed) {
  std::mt19937 rng(seed);
  const double width = cells * h;
  std::uniform_real_distribution<double> ux(x0, x0 + width), uy(y0, y0 + width), unit(0.0, 1.0);
  std::vector<Point> p;
  // the bounding box: its corners fix the origin of the cell grid at (x0, y0)
  p.push_back({x0, y0});
  p.push_back({x0 + width, y0 + width});
  p.push_back({x0, y0 + width});
  p.push_back({x0 + width, y0});
  for (int k = 0; k < 400; ++k) p.push_back({ux(rng), uy(rng)});
  for (int a = 0; a <= cells; ++a) {
    for (int b = 0; b <= cells; ++b) {
      if ((a + b) % 2 == 0) p.push_back({x0 + a * h, y0 + b * h});  // on cell corners
    }
    p.push_back({x0 + a * h, uy(rng)});  // on vertical edges
    p.push_back({ux(rng), y0 + a * h});  // on horizontal edges
    p.push_back({x0, uy(rng)});          // on the box sides
    p.push_back({x0 + width, uy(rng)});
    p.push_back({ux(rng), y0});
    p.push_back({ux(rng), y0 + width});
  }
  // pairs a hair less than one cell size apart, from an edge to just before the next edge: if the
  // cell coordinate of the first rounded down and that of the second up, they would sit two cells
  // apart and a radius-h query would miss them
  for (int k = 0; k < cells; ++k) {
    const double y = y0 + unit(rng) * width, x = x0 + unit(rng) * width;
    p.push_back({x0 + k * h, y});
    p.push_back({std::nextafter(x0 + (k + 1) * h, x0), y});
    p.push_back({x, y0 + k * h});
    p.push_back({x, std::nextafter(y0 + (k + 1) * h, y0)});
  }
  return p;
}

void expectSameNeighbours(const std::vector<Point>& p, const CellList<2>& list, double radius) {
  long long pairs = 0;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    std::vector<Hit> got = cellListNeighbours(list, i, radius);
    std::vector<Hit> want = bruteForceNeighbours(p, i, radius);
    std::sort(got.begin(), got.end());  // the brute force is in index order already
    ASSERT_EQ(got.size(), want.size()) << "particle " << i << " (" << p[i].x << ", " << p[i].y << "), radius "
                                       << radius;
    for (size_t k = 0; k < got.size(); ++k) {
      ASSERT_EQ(got[k].j, want[k].j) << "particle " << i;
      EXPECT_EQ(got[k].dx, want[k].dx);
      EXPECT_EQ(got[k].dy, want[k].dy);
      EXPECT_EQ(got[k].r, want[k].r);
    }
    pairs += static_cast<long long>(want.size());
  }
  EXPECT_GT(pairs, 0);  // the test must exercise something
}

//! The neighbour set of every particle equals the brute-force set (no miss, no duplicate, no extra),
//! with bitwise equal dx, dy, r, for radii from 0.3 h to exactly h, on an origin and cell size that
//! are not exactly representable multiples (so the edge particles test the rounding of the cell
//! coordinate), and on an origin at 0 with a power-of-two cell size (exact edges).
TEST(CellList, MatchesBruteForceIncludingEdgeParticles) {
  struct Grid {
    double h, x0, y0;
    unsigned seed;
  };
  for (const Grid g : {Grid{0.0084, -0.3, 0.17, 1u}, Grid{0.125, 0.0, 0.0, 2u}, Grid{3.1e-3, 1.0e3, -7.7, 3u}}) {
    const std::vector<Point> p = awkwardCloud(g.h, g.x0, g.y0, 12, g.seed);
    CellList<2> list;
    list.build(toView(p), g.h);
    ASSERT_EQ(list.size(), static_cast<int>(p.size()));
    EXPECT_EQ(list.cellSize(), g.h);
    for (const double fraction : {1.0, 0.999, 0.7, 0.3}) {
      SCOPED_TRACE("h = " + std::to_string(g.h) + ", radius = " + std::to_string(fraction) + " h");
      expectSameNeighbours(p, list, fraction * g.h);
    }
  }
}

//! A degenerate bounding box (all particles on one horizontal line: a single row of cells) and a
//! cell size much larger than the cloud (a single cell) still give the brute-force neighbours.
TEST(CellList, MatchesBruteForceOnDegenerateBoxes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point> line;
  for (int k = 0; k < 200; ++k) line.push_back({u(rng), 0.25});
  CellList<2> list;
  list.build(toView(line), 0.05);
  expectSameNeighbours(line, list, 0.05);
  expectSameNeighbours(line, list, 0.01);

  std::vector<Point> blob;
  for (int k = 0; k < 100; ++k) blob.push_back({u(rng), u(rng)});
  list.build(toView(blob), 10.0);
  EXPECT_EQ(list.numCells(), 1);
  expectSameNeighbours(blob, list, 10.0);
  expectSameNeighbours(blob, list, 0.2);
}

//! Neighbour order is deterministic: two independent builds on the same positions report every
//! particle's neighbours in the same sequence (so every floating-point sum is reproducible).
//! Also, the order does not depend on the query radius beyond dropping far particles: the
//! sequence for a small radius is the sub-sequence of the one for the full radius.
TEST(CellList, OrderIsDeterministic) {
  const std::vector<Point> p = awkwardCloud(0.0084, -0.3, 0.17, 10, 5u);
  CellList<2> first, second;
  first.build(toView(p), 0.0084);
  second.build(toView(p), 0.0084);
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const std::vector<Hit> a = cellListNeighbours(first, i, 0.0084);
    const std::vector<Hit> b = cellListNeighbours(second, i, 0.0084);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k].j, b[k].j) << "particle " << i << ", position " << k;
    std::vector<int> filtered;
    for (const Hit& h : a)
      if (h.r < 0.004) filtered.push_back(h.j);
    std::vector<int> small;
    for (const Hit& h : cellListNeighbours(first, i, 0.004)) small.push_back(h.j);
    EXPECT_EQ(filtered, small) << "particle " << i;
  }
}

//! The cell list follows the positions it was built on (a shallow copy): moving a particle inside
//! its cell and querying again reports the new offset without a rebuild.
TEST(CellList, SeesPositionsAsTheyAreWhenQueried) {
  const std::vector<Point> p = {{0.0, 0.0}, {0.5, 0.0}, {0.9, 0.9}};
  VectorView<2> v = toView(p);
  CellList<2> list;
  list.build(v, 1.0);
  auto h = Kokkos::create_mirror_view(v);
  Kokkos::deep_copy(h, v);
  h(1, 0) = 0.25;
  Kokkos::deep_copy(v, h);
  const std::vector<Hit> hits = cellListNeighbours(list, 0, 0.6);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].j, 1);
  EXPECT_EQ(hits[0].dx, 0.25);
}

//! The query particles walk their candidates, the others the 3x3 block of cells: the same
//! neighbours in the same order with the same bits, so that keeping candidates changes no result.
//! The block walk is reached by building the same positions with no query particle.
TEST(CellList, CandidatesGiveTheBlockWalkInItsOrder) {
  const std::vector<Point> p = awkwardCloud(0.0084, -0.3, 0.17, 10, 11u);
  const VectorView<2> v = toView(p);
  const int n = static_cast<int>(p.size());
  trimps::GlobalIdView key("key", n);
  Kokkos::parallel_for(
      trimps::RangePolicy(0, n), KOKKOS_LAMBDA(const int i) { key(i) = (7919LL * i) % 10007; });
  CellList<2> queries, blocks;
  queries.build(v, 0.0084, n, key);
  blocks.build(v, 0.0084, 0, key);
  long long pairs = 0;
  for (int i = 0; i < n; ++i)
    for (double radius : {0.0084, 0.005}) {
      const std::vector<Hit> a = cellListNeighbours(queries, i, radius);
      const std::vector<Hit> b = cellListNeighbours(blocks, i, radius);
      ASSERT_EQ(a.size(), b.size()) << "particle " << i;
      for (size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k].j, b[k].j) << "particle " << i << ", position " << k;
        EXPECT_EQ(a[k].dx, b[k].dx);
        EXPECT_EQ(a[k].dy, b[k].dy);
        EXPECT_EQ(a[k].r, b[k].r);
      }
      pairs += static_cast<long long>(a.size());
    }
  EXPECT_GT(pairs, 0);
}

//! After the particles move (each by up to 0.1 h in x and y, as the prediction moves them before the
//! collision step queries the same list), a query of radius 0.5 h still finds exactly the pairs
//! within 0.5 h of the new positions: they were within 0.5 h + 2 x 0.15 h < h at the build.
TEST(CellList, FindsCloseNeighboursAfterParticlesMove) {
  std::vector<Point> p = awkwardCloud(0.0084, -0.3, 0.17, 10, 13u);
  VectorView<2> v = toView(p);
  CellList<2> list;
  list.build(v, 0.0084);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> d(-0.1 * 0.0084, 0.1 * 0.0084);
  for (Point& q : p) {
    q.x += d(rng);
    q.y += d(rng);
  }
  Kokkos::deep_copy(v, toView(p));
  expectSameNeighbours(p, list, 0.5 * 0.0084);
}

//! A non-finite position (NaN or inf, a blown-up run) throws std::runtime_error; a non-positive
//! or NaN cell size throws std::invalid_argument.
TEST(CellList, RejectsNonFinitePositionsAndBadCellSize) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CellList<2> list;
  EXPECT_THROW(list.build(toView({{0.0, 0.0}, {nan, 1.0}}), 0.1), std::runtime_error);
  EXPECT_THROW(list.build(toView({{0.0, 0.0}, {1.0, inf}}), 0.1), std::runtime_error);
  EXPECT_THROW(list.build(toView({{-inf, 0.0}, {1.0, 1.0}}), 0.1), std::runtime_error);
  EXPECT_THROW(list.build(toView({{0.0, 0.0}, {1.0, 1.0}}), 0.0), std::invalid_argument);
  EXPECT_THROW(list.build(toView({{0.0, 0.0}, {1.0, 1.0}}), -0.1), std::invalid_argument);
  EXPECT_THROW(list.build(toView({{0.0, 0.0}, {1.0, 1.0}}), nan), std::invalid_argument);
}

//! An exactly coincident pair (r = 0, where the kernel is singular) is skipped in both directions,
//! while both members still see a third particle at the same offset.
TEST(CellList, SkipsCoincidentPairs) {
  const std::vector<Point> p = {{0.3, 0.4}, {0.3, 0.4}, {0.35, 0.4}};
  CellList<2> list;
  list.build(toView(p), 0.1);
  for (int i : {0, 1}) {
    const std::vector<Hit> hits = cellListNeighbours(list, i, 0.1);
    ASSERT_EQ(hits.size(), 1u) << i;
    EXPECT_EQ(hits[0].j, 2);
    EXPECT_EQ(hits[0].dx, 0.35 - 0.3);
    EXPECT_EQ(hits[0].dy, 0.0);
  }
  std::vector<Hit> third = cellListNeighbours(list, 2, 0.1);
  std::sort(third.begin(), third.end());
  ASSERT_EQ(third.size(), 2u);
  EXPECT_EQ(third[0].j, 0);
  EXPECT_EQ(third[1].j, 1);
}

//! An empty set builds and has no particles; a single particle has no neighbours.
TEST(CellList, HandlesEmptyAndSingleParticleSets) {
  CellList<2> list;
  EXPECT_NO_THROW(list.build(VectorView<2>("empty", 0), 0.1));
  EXPECT_EQ(list.size(), 0);
  list.build(toView({{1.0, 2.0}}), 0.1);
  EXPECT_TRUE(cellListNeighbours(list, 0, 0.1).empty());
}

//! In 3D: the neighbour set of every particle of a random cloud with particles on cell faces,
//! edges and corners equals the brute-force set, with bitwise equal r_ij and r (formed the same
//! way: dx dx + dy dy + dz dz, then sqrt), for the owned-and-ghost build with a sort key too; and the
//! order is the same whatever the particles' local numbering.
TEST(CellList, ThreeDimensionsMatchBruteForce) {
  const double h = 0.1 * (1.0 + 1.0 / 7.0), x0 = 0.3, y0 = -0.2, z0 = 1.1;
  const int cells = 5;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::array<double, 3>> p;
  for (int k = 0; k < 600; ++k)
    p.push_back({x0 + cells * h * unit(rng), y0 + cells * h * unit(rng), z0 + cells * h * unit(rng)});
  for (int a = 0; a <= cells; ++a) {
    for (int b = 0; b <= cells; b += 2) {
      p.push_back({x0 + a * h, y0 + b * h, z0 + cells * h * unit(rng)});  // on cell edges along z
      p.push_back({x0 + cells * h * unit(rng), y0 + a * h, z0 + b * h});  // along x
      p.push_back({x0 + a * h, y0 + b * h, z0 + a * h});                  // on corners
    }
  }
  const int n = static_cast<int>(p.size());
  VectorView<3> v("positions", n);
  trimps::GlobalIdView key("key", n);
  {
    auto hv = Kokkos::create_mirror_view(v);
    auto hk = Kokkos::create_mirror_view(key);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) hv(i, d) = p[i][d];
      hk(i) = 1000 + i;
    }
    Kokkos::deep_copy(v, hv);
    Kokkos::deep_copy(key, hk);
  }
  for (const double radius : {0.35 * h, 0.8 * h, h}) {
    for (const bool withCandidates : {false, true}) {
      CellList<3> list;
      list.build(v, h, n - 50, key, withCandidates);  // the last 50 are ghosts: binned, not queried
      ASSERT_EQ(list.size(), n - 50);
      long long pairs = 0;
      for (int i = 0; i < n - 50; ++i) {
        std::vector<std::tuple<int, double, double, double, double>> got, want;
        list.forEachNeighbor(i, radius,
                             [&](int j, const auto& rij, double r) { got.emplace_back(j, rij[0], rij[1], rij[2], r); });
        for (int j = 0; j < n; ++j) {
          if (j == i) continue;
          const double dx = p[j][0] - p[i][0], dy = p[j][1] - p[i][1], dz = p[j][2] - p[i][2];
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 > 0.0 && r2 < radius * radius) want.emplace_back(j, dx, dy, dz, std::sqrt(r2));
        }
        std::sort(got.begin(), got.end());
        ASSERT_EQ(got, want) << "particle " << i << ", radius " << radius;
        pairs += static_cast<long long>(want.size());
      }
      EXPECT_GT(pairs, 100);
    }
  }
  // The 27 cells around a particle at a cell's centre: its block must reach every one of them. A
  // particle 0.55 h from it along each axis that differs (so in each of the 26 neighbouring cells,
  // at most 0.55 sqrt(3) h = 0.95 h away) is seen by a query of radius h.
  std::vector<std::array<double, 3>> block;
  const double centre = 2.5 * h;
  for (int c = -1; c <= 1; ++c)
    for (int b = -1; b <= 1; ++b)
      for (int a = -1; a <= 1; ++a)
        block.push_back({centre + 0.55 * a * h, centre + 0.55 * b * h, centre + 0.55 * c * h});
  VectorView<3> bv("block", block.size());
  auto hb = Kokkos::create_mirror_view(bv);
  for (size_t i = 0; i < block.size(); ++i)
    for (int d = 0; d < 3; ++d) hb(i, d) = block[i][d];
  Kokkos::deep_copy(bv, hb);
  CellList<3> list;
  list.build(bv, h);
  int seen = 0;
  list.forEachNeighbor(13, h, [&](int, const auto&, double) { ++seen; });  // 13: the centre
  EXPECT_EQ(seen, 26);
}

}  // namespace
