//! \file BoxGeometryTest.cpp
//! 3D box geometry: a tank's particles are exactly those of an independent copy of the box algorithm
//! (positions bit for bit, kinds, global-id order) and its hand-counted wall and dummy shells; an
//! obstacle's wall, dummy and hollow layers are counted by hand and the fluid fills around it; the
//! still-water level cuts whole layers; faces and normals; the estimate bounds the count made; every
//! fluid particle by the walls (floor, sides, edges, corners, an obstacle) has all 32 lattice
//! neighbours within 2.1 l0, and without dummy layers it does not; bad geometry is a GeometryError
//! naming the key path; the 3.22 m tank at l0 = 2 cm is generated well under a second.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "trimps/geometry/BoxGeometry.hpp"

namespace {

using trimps::BoxGeometry3D;
using trimps::BoxShape3D;
using trimps::FluidBox3D;
using trimps::ParticleKind;
using trimps::SeedParticle3D;
using trimps::Vec3;

constexpr double l0 = 0.01;
constexpr double infinity = std::numeric_limits<double>::infinity();

BoxShape3D box(const std::string& name, const std::string& path, Vec3 min, Vec3 max, int wall = 2, int dummy = 2) {
  BoxShape3D b;
  b.name = name;
  b.path = path;
  b.min = min;
  b.max = max;
  b.wallLayers = wall;
  b.dummyLayers = dummy;
  return b;
}

FluidBox3D fluid(const std::string& name, Vec3 min, Vec3 max, double level = infinity) {
  return {name, "geometry/fluid/" + name, min, max, level};
}

Vec3 at(Vec3 o, double i, double j, double k) { return {o.x + i * l0, o.y + j * l0, o.z + k * l0}; }

//! A tank of nx x ny x nz cells from corner o, with a fluid box of fx x fy x fz cells in its corner.
BoxGeometry3D tankGeometry(Vec3 o, long long nx, long long ny, long long nz, long long fx, long long fy, long long fz,
                           int wall = 2, int dummy = 2) {
  BoxGeometry3D g;
  g.spacing = l0;
  g.hasTank = true;
  g.tank = box("tank", "geometry/tank", o, at(o, nx, ny, nz), wall, dummy);
  g.fluids.push_back(fluid("water", o, at(o, fx, fy, fz)));
  return g;
}

struct Counts {
  long long fluid = 0, wall = 0, dummy = 0;
};
Counts countsOf(const std::vector<SeedParticle3D>& p) {
  Counts n;
  for (const auto& s : p) {
    if (s.kind == ParticleKind::Fluid) ++n.fluid;
    else if (s.kind == ParticleKind::Wall) ++n.wall;
    else ++n.dummy;
  }
  return n;
}

// The tank written out directly, as an independent reference: the fluid block, then the shell
// layer by layer, each point's layer the max norm of how far its index lies outside the interior.
std::vector<SeedParticle3D> referenceTank(Vec3 o, long long nx, long long ny, long long nz, long long fx, long long fy,
                                          long long fz, int wall, int dummy) {
  std::vector<SeedParticle3D> seeds;
  auto point = [&](long long i, long long j, long long k, ParticleKind kind) {
    return SeedParticle3D{o.x + (i + 0.5) * l0, o.y + (j + 0.5) * l0, o.z + (k + 0.5) * l0, kind};
  };
  for (long long k = 0; k < fz; ++k)
    for (long long j = 0; j < fy; ++j)
      for (long long i = 0; i < fx; ++i) seeds.push_back(point(i, j, k, ParticleKind::Fluid));
  const long long layers = wall + dummy;
  for (long long k = -layers; k < nz; ++k)
    for (long long j = -layers; j < ny + layers; ++j)
      for (long long i = -layers; i < nx + layers; ++i) {
        const long long layer = std::max({-1 - i, i - nx, -1 - j, j - ny, -1 - k});
        if (layer >= 0) seeds.push_back(point(i, j, k, layer < wall ? ParticleKind::Wall : ParticleKind::Dummy));
      }
  return seeds;
}

void expectError(const BoxGeometry3D& g, const std::vector<std::string>& contains) {
  try {
    trimps::checkAndGenerateBoxes(g);
    ADD_FAILURE() << "no GeometryError; expected one with " << contains.front();
  } catch (const trimps::GeometryError& e) {
    const std::string what = e.what();
    for (const auto& text : contains) EXPECT_NE(what.find(text), std::string::npos) << what << "\n  lacks: " << text;
  }
}

TEST(BoxGeometry, TankIsTheDirectBoxGeneration) {
  struct Config {
    Vec3 o;
    long long nx, ny, nz, fx, fy, fz;
    int wall, dummy;
  };
  for (const Config& k :
       {Config{{0.0, 0.0, 0.0}, 10, 8, 6, 10, 8, 4, 2, 2}, Config{{-0.13, 0.07, 0.2}, 7, 9, 5, 3, 2, 5, 1, 0},
        Config{{0.25, -0.4, -1.0}, 5, 4, 12, 5, 4, 12, 3, 4}}) {
    const auto g = tankGeometry(k.o, k.nx, k.ny, k.nz, k.fx, k.fy, k.fz, k.wall, k.dummy);
    const auto made = trimps::checkAndGenerateBoxes(g);
    const auto reference = referenceTank(k.o, k.nx, k.ny, k.nz, k.fx, k.fy, k.fz, k.wall, k.dummy);
    ASSERT_EQ(made.size(), reference.size());
    for (size_t n = 0; n < reference.size(); ++n) {
      ASSERT_EQ(made[n].x, reference[n].x) << n;  // bit for bit, in global-id order
      ASSERT_EQ(made[n].y, reference[n].y) << n;
      ASSERT_EQ(made[n].z, reference[n].z) << n;
      ASSERT_EQ(made[n].kind, reference[n].kind) << n;
    }
    // The shells: the box grown by the layers on four sides and below, less the interior.
    const long long layers = k.wall + k.dummy, interior = k.nx * k.ny * k.nz;
    const long long wall = (k.nx + 2 * k.wall) * (k.ny + 2 * k.wall) * (k.nz + k.wall) - interior;
    const long long solid = (k.nx + 2 * layers) * (k.ny + 2 * layers) * (k.nz + layers) - interior;
    const Counts n = countsOf(made);
    EXPECT_EQ(n.fluid, k.fx * k.fy * k.fz);
    EXPECT_EQ(n.wall, wall);
    EXPECT_EQ(n.dummy, solid - wall);
  }
}

TEST(BoxGeometry, HandCountedTank) {
  // 10 x 8 x 6 cells, 2 + 2 layers: walls 14 x 12 x 8 - 480 = 864, walls and dummies
  // 18 x 16 x 10 - 480 = 2400.
  const auto p = trimps::checkAndGenerateBoxes(tankGeometry({0.0, 0.0, 0.0}, 10, 8, 6, 10, 8, 4));
  const Counts n = countsOf(p);
  EXPECT_EQ(n.fluid, 320);
  EXPECT_EQ(n.wall, 864);
  EXPECT_EQ(n.dummy, 1536);
  // Part by part: 10 x 8 x 4 = 320 under the interior; beside it 2 (10 + 8) x 6 x 4 = 864, the vertical
  // edges 4 x (4 x 4) x 6 = 384; below the floor's edges 2 (10 + 8) x 4 x 4 = 576, its corners 4 x 4^3 = 256.
  EXPECT_EQ(n.wall + n.dummy, 320 + 864 + 384 + 576 + 256);
  // Lattice positions: cell centres, none above the top (z = 0.06), none closer than l0 to another.
  std::set<std::tuple<long long, long long, long long>> seen;
  for (const auto& s : p) {
    const double i = s.x / l0 - 0.5, j = s.y / l0 - 0.5, k = s.z / l0 - 0.5;
    EXPECT_NEAR(i, std::round(i), 1.0e-9);
    EXPECT_NEAR(j, std::round(j), 1.0e-9);
    EXPECT_NEAR(k, std::round(k), 1.0e-9);
    EXPECT_LT(s.z, 0.06);
    EXPECT_GT(s.z, -0.04);
    EXPECT_TRUE(seen.insert({std::llround(i), std::llround(j), std::llround(k)}).second) << "twice";
  }
  // The first fluid particle is the lowest corner cell's centre, the second its x neighbour; the
  // tank's first is the corner block's lowest corner.
  EXPECT_DOUBLE_EQ(p[0].x, 0.005);
  EXPECT_DOUBLE_EQ(p[0].y, 0.005);
  EXPECT_DOUBLE_EQ(p[0].z, 0.005);
  EXPECT_DOUBLE_EQ(p[1].x, 0.015);
  EXPECT_DOUBLE_EQ(p[1].y, 0.005);
  EXPECT_DOUBLE_EQ(p[10].y, 0.015);
  EXPECT_DOUBLE_EQ(p[80].z, 0.015);
  EXPECT_DOUBLE_EQ(p[320].x, -0.035);
  EXPECT_DOUBLE_EQ(p[320].y, -0.035);
  EXPECT_DOUBLE_EQ(p[320].z, -0.035);
  EXPECT_EQ(p[320].kind, ParticleKind::Dummy);
}

// A tank of 30 x 20 x 16 cells with an obstacle of 12 x 10 x 9 cells on its floor, water to 12 cells.
BoxGeometry3D obstacleGeometry() {
  BoxGeometry3D g = tankGeometry({0.0, 0.0, 0.0}, 30, 20, 16, 30, 20, 12);
  g.obstacles.push_back(box("block", "geometry/obstacles/block", {0.1, 0.05, 0.0}, {0.22, 0.15, 0.09}));
  return g;
}

TEST(BoxGeometry, ObstacleLayersAndTheFluidAroundIt) {
  const BoxGeometry3D g = obstacleGeometry();
  const auto p = trimps::checkAndGenerateBoxes(g);
  const Counts n = countsOf(p);
  // The obstacle: 12 x 10 x 9 = 1080 points; deeper than 2 l0: 8 x 6 x 5 = 240, deeper than 4 l0:
  // 4 x 2 x 1 = 8 (hollow). Walls 1080 - 240 = 840, dummies 240 - 8 = 232.
  const long long interior = 30 * 20 * 16;
  const long long tankWall = 34 * 24 * 18 - interior, tankSolid = 38 * 28 * 20 - interior;
  EXPECT_EQ(n.fluid, 30 * 20 * 12 - 1080);
  EXPECT_EQ(n.wall, tankWall + 840);
  EXPECT_EQ(n.dummy, tankSolid - tankWall + 232);
  // Global ids: fluid, the tank's particles, then the obstacle's, each with x fastest, then y, then z.
  const size_t fluidEnd = static_cast<size_t>(n.fluid), tankEnd = fluidEnd + static_cast<size_t>(tankSolid);
  ASSERT_EQ(p.size(), tankEnd + 1072);
  auto inObstacle = [](const SeedParticle3D& s) {
    return s.x > 0.1 && s.x < 0.22 && s.y > 0.05 && s.y < 0.15 && s.z > 0.0 && s.z < 0.09;
  };
  auto before = [](const SeedParticle3D& a, const SeedParticle3D& b) {
    return std::make_tuple(a.z, a.y, a.x) < std::make_tuple(b.z, b.y, b.x);
  };
  for (size_t k = 0; k < p.size(); ++k) {
    const bool group = k < fluidEnd ? p[k].kind == ParticleKind::Fluid : p[k].kind != ParticleKind::Fluid;
    EXPECT_TRUE(group) << k;
    EXPECT_EQ(inObstacle(p[k]), k >= tankEnd) << k;
    if (k + 1 != fluidEnd && k + 1 != tankEnd && k + 1 < p.size()) EXPECT_TRUE(before(p[k], p[k + 1])) << k;
  }
  // Layer by layer: the obstacle's wall at depth 0.5 and 1.5 l0, dummies at 2.5 and 3.5 l0.
  for (size_t k = tankEnd; k < p.size(); ++k) {
    const SeedParticle3D& s = p[k];
    const double depth = std::min({s.x - 0.1, 0.22 - s.x, s.y - 0.05, 0.15 - s.y, s.z, 0.09 - s.z});
    EXPECT_EQ(s.kind, depth < 2.0 * l0 ? ParticleKind::Wall : ParticleKind::Dummy) << k;
    EXPECT_LT(depth, 4.0 * l0) << k;
  }
  // Three wall layers and no dummy layer: the 6 x 4 x 3 = 72 points deeper than 3 l0 are hollow.
  BoxGeometry3D h = g;
  h.obstacles[0].wallLayers = 3;
  h.obstacles[0].dummyLayers = 0;
  const Counts m = countsOf(trimps::checkAndGenerateBoxes(h));
  EXPECT_EQ(m.wall, tankWall + 1080 - 6 * 4 * 3);
  EXPECT_EQ(m.dummy, tankSolid - tankWall);
  EXPECT_EQ(m.fluid, n.fluid);  // the hollow holds no fluid
}

TEST(BoxGeometry, TheLevelCutsWholeLayers) {
  BoxGeometry3D g = tankGeometry({0.0, 0.0, 0.0}, 10, 8, 6, 10, 8, 6);
  // z centres 0.005, 0.015, 0.025 lie below 0.032 and below 0.03 (a cell face), 0.035 does not.
  for (double level : {0.032, 0.03}) {
    g.fluids[0].level = level;
    const auto p = trimps::checkAndGenerateBoxes(g);
    EXPECT_EQ(countsOf(p).fluid, 10 * 8 * 3) << level;
    for (const auto& s : p)
      if (s.kind == ParticleKind::Fluid) EXPECT_LT(s.z, level);
  }
  g.fluids[0].level = 1.0;  // above the box: the box's top
  EXPECT_EQ(countsOf(trimps::checkAndGenerateBoxes(g)).fluid, 10 * 8 * 6);
  // A second box beside the first, level cut: the tank's rest, half full.
  g.fluids[0].max.x = 0.04;
  g.fluids.push_back(fluid("rest", {0.04, 0.0, 0.0}, {0.1, 0.08, 0.06}, 0.03));
  const auto p = trimps::checkAndGenerateBoxes(g);
  EXPECT_EQ(countsOf(p).fluid, 4 * 8 * 6 + 6 * 8 * 3);
  // Fluid outside the tank is dropped: a box reaching out through the right wall keeps its inner part.
  g.fluids[1].max.x = 0.18;
  EXPECT_EQ(countsOf(trimps::checkAndGenerateBoxes(g)).fluid, 4 * 8 * 6 + 6 * 8 * 3);
}

TEST(BoxGeometry, FacesAndNormals) {
  const BoxGeometry3D g = obstacleGeometry();
  const auto faces = trimps::boxGeometryFaces(g);
  const std::vector<std::string> names{"left",        "right",       "front",       "back",
                                       "bottom",      "block x min", "block x max", "block y min",
                                       "block y max", "block z min", "block z max"};
  ASSERT_EQ(faces.size(), names.size());
  auto dot = [](Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  auto inBox = [](Vec3 p, Vec3 a, Vec3 b) {
    return p.x > a.x && p.x < b.x && p.y > a.y && p.y < b.y && p.z > a.z && p.z < b.z;
  };
  for (size_t k = 0; k < faces.size(); ++k) {
    const auto& f = faces[k];
    EXPECT_EQ(f.name, names[k]);
    EXPECT_DOUBLE_EQ(dot(f.normal, f.normal), 1.0) << f.name;
    EXPECT_EQ(dot(f.normal, f.edgeU), 0.0) << f.name;
    EXPECT_EQ(dot(f.normal, f.edgeV), 0.0) << f.name;
    EXPECT_EQ(dot(f.edgeU, f.edgeV), 0.0) << f.name;
    // Just off the face's centre along the normal: in the wall (out of the tank, into the obstacle).
    const Vec3 c{f.corner.x + 0.5 * (f.edgeU.x + f.edgeV.x), f.corner.y + 0.5 * (f.edgeU.y + f.edgeV.y),
                 f.corner.z + 0.5 * (f.edgeU.z + f.edgeV.z)};
    const Vec3 ahead{c.x + 1.0e-3 * f.normal.x, c.y + 1.0e-3 * f.normal.y, c.z + 1.0e-3 * f.normal.z};
    if (k < 5) EXPECT_FALSE(inBox(ahead, g.tank.min, g.tank.max)) << f.name;
    else EXPECT_TRUE(inBox(ahead, g.obstacles[0].min, g.obstacles[0].max)) << f.name;
  }
  // The tank's faces by hand: the floor spans 0.3 x 0.2 at z = 0, the right wall x = 0.3, 0.2 x 0.16.
  EXPECT_EQ(faces[4].edgeU.x, 0.3);
  EXPECT_EQ(faces[4].edgeV.y, 0.2);
  EXPECT_EQ(faces[4].normal.z, -1.0);
  EXPECT_EQ(faces[1].corner.x, 0.3);
  EXPECT_EQ(faces[1].edgeU.y, 0.2);
  EXPECT_EQ(faces[1].edgeV.z, 0.16);
  EXPECT_EQ(faces[1].normal.x, 1.0);
  // The obstacle's top at z = 0.09, facing down into it, spanning its 0.12 x 0.1.
  EXPECT_EQ(faces[10].corner.z, 0.09);
  EXPECT_NEAR(faces[10].edgeU.x, 0.12, 1.0e-15);
  EXPECT_NEAR(faces[10].edgeV.y, 0.1, 1.0e-15);
  EXPECT_EQ(faces[10].normal.z, -1.0);
}

// --- neighbourhoods ----------------------------------------------------------------------------

//! Lattice neighbours within 2.1 l0 (offsets with i^2 + j^2 + k^2 <= 4): 6 + 12 + 8 + 6 = 32.
struct Neighbourhood {
  std::set<std::tuple<long long, long long, long long>> points;
  explicit Neighbourhood(const std::vector<SeedParticle3D>& p) {
    for (const auto& s : p)
      points.insert({std::llround(s.x / l0 - 0.5), std::llround(s.y / l0 - 0.5), std::llround(s.z / l0 - 0.5)});
  }
  int around(long long i, long long j, long long k) const {
    int n = 0;
    for (long long a = -2; a <= 2; ++a)
      for (long long b = -2; b <= 2; ++b)
        for (long long c = -2; c <= 2; ++c)
          if ((a != 0 || b != 0 || c != 0) && a * a + b * b + c * c <= 4.41 && points.count({i + a, j + b, k + c})) ++n;
    return n;
  }
};

TEST(BoxGeometry, FluidByTheWallsHasAFullNeighbourhood) {
  // A tank full of water (20 x 16 x 10 cells): every fluid particle whose neighbourhood stays below
  // the free surface (z index <= 7) has all 32, at the floor, the sides, the edges and the corners.
  const auto p = trimps::checkAndGenerateBoxes(tankGeometry({0.0, 0.0, 0.0}, 20, 16, 10, 20, 16, 10));
  const Neighbourhood lattice(p);
  EXPECT_EQ(lattice.around(10, 8, 0), 32) << "the floor's centre";
  EXPECT_EQ(lattice.around(0, 0, 0), 32) << "a corner";
  EXPECT_EQ(lattice.around(19, 15, 0), 32) << "the opposite corner";
  EXPECT_EQ(lattice.around(0, 8, 5), 32) << "the left side";
  int checked = 0;
  for (const auto& s : p) {
    if (s.kind != ParticleKind::Fluid || s.z > 0.08) continue;
    ++checked;
    EXPECT_EQ(lattice.around(std::llround(s.x / l0 - 0.5), std::llround(s.y / l0 - 0.5), std::llround(s.z / l0 - 0.5)),
              32)
        << "(" << s.x << ", " << s.y << ", " << s.z << ")";
  }
  EXPECT_EQ(checked, 20 * 16 * 8);
  // Around an obstacle too: the fluid on its top and by its sides.
  const auto q = trimps::checkAndGenerateBoxes(obstacleGeometry());
  const Neighbourhood withObstacle(q);
  EXPECT_EQ(withObstacle.around(15, 10, 9), 32) << "on the obstacle's top";
  EXPECT_EQ(withObstacle.around(9, 10, 4), 32) << "by its x min face";
  EXPECT_EQ(withObstacle.around(9, 4, 0), 32) << "by its edge, on the floor";
}

TEST(BoxGeometry, TheNeighbourhoodCheckFailsWithoutDummyLayers) {
  // One wall layer, no dummies: the corner particle misses every neighbour two layers out.
  const auto p = trimps::checkAndGenerateBoxes(tankGeometry({0.0, 0.0, 0.0}, 10, 10, 10, 10, 10, 10, 1, 0));
  const Neighbourhood lattice(p);
  EXPECT_LT(lattice.around(0, 0, 0), 32);
  EXPECT_LT(lattice.around(5, 5, 0), 32);
}

// --- estimate ----------------------------------------------------------------------------------

// The estimate that refuses a case too large before generating it: never below the count made, and
// within a factor 1.5 of it, on tanks, thick walls, an obstacle, an off-lattice obstacle and two fluid boxes.
TEST(BoxGeometry, EstimateBoundsTheParticlesMade) {
  BoxGeometry3D offLattice = tankGeometry({0.0, 0.0, 0.0}, 40, 20, 20, 20, 20, 10);
  offLattice.obstacles.push_back(box("rock", "geometry/obstacles/rock", {0.253, 0.061, 0.0}, {0.3337, 0.1427, 0.081}));
  BoxGeometry3D twoBoxes = tankGeometry({0.0, 0.0, 0.0}, 30, 10, 20, 10, 10, 15);
  twoBoxes.fluids.push_back(fluid("pool", {0.2, 0.0, 0.0}, {0.3, 0.1, 0.2}, 0.043));
  const std::vector<std::pair<std::string, BoxGeometry3D>> cases = {
      {"small tank", tankGeometry({0.0, 0.0, 0.0}, 10, 8, 6, 10, 8, 4)},
      {"tank", tankGeometry({0.1, -0.2, 0.3}, 40, 30, 25, 20, 30, 15)},
      {"thick walls", tankGeometry({0.0, 0.0, 0.0}, 20, 20, 20, 20, 20, 10, 3, 4)},
      {"obstacle", obstacleGeometry()},
      {"off-lattice obstacle", offLattice},
      {"two boxes", twoBoxes}};
  for (const auto& [name, g] : cases) {
    const double made = static_cast<double>(trimps::checkAndGenerateBoxes(g).size());
    const trimps::GeometryEstimate estimate = trimps::estimateBoxGeometry(g);
    std::cout << "  " << name << ": " << made << " particles, estimate " << estimate.particles << " ("
              << estimate.particles / made << " times), " << estimate.latticePoints << " lattice points\n";
    EXPECT_GE(estimate.particles, made) << name;
    EXPECT_LE(estimate.particles, 1.5 * made) << name;
    EXPECT_GE(estimate.latticePoints, estimate.particles) << name;
  }
  // A coordinate that is not finite gives an infinite estimate, which no limit admits.
  BoxGeometry3D g = tankGeometry({0.0, 0.0, 0.0}, 10, 8, 6, 10, 8, 4);
  g.fluids[0].max.y = std::nan("");
  EXPECT_FALSE(trimps::estimateBoxGeometry(g).particles <= 1.0e300);
  g = tankGeometry({0.0, 0.0, 0.0}, 10, 8, 6, 10, 8, 4);
  g.tank.max.z = infinity;
  EXPECT_FALSE(trimps::estimateBoxGeometry(g).particles <= 1.0e300);
}

// --- errors ------------------------------------------------------------------------------------

TEST(BoxGeometry, BadGeometryIsRejected) {
  const BoxGeometry3D good = obstacleGeometry();
  EXPECT_NO_THROW(trimps::checkAndGenerateBoxes(good));

  BoxGeometry3D g = good;
  g.spacing = 0.0;
  expectError(g, {"geometry: ", "spacing", "positive"});
  g.spacing = std::nan("");
  expectError(g, {"geometry: ", "spacing"});

  g = good;
  g.hasTank = false;
  g.obstacles.clear();
  expectError(g, {"geometry: has no wall"});
  g = good;
  g.fluids.clear();
  expectError(g, {"geometry: has no fluid"});

  g = good;
  g.tank.max.y = g.tank.min.y;
  expectError(g, {"geometry/tank: has a non-positive or non-finite size along y", "y min 0, y max 0"});
  g = good;
  g.obstacles[0].max.z = -0.1;
  expectError(g, {"geometry/obstacles/block: has a non-positive or non-finite size along z"});
  g = good;
  g.obstacles[0].min.x = std::nan("");
  expectError(g, {"geometry/obstacles/block: has a non-positive or non-finite size along x"});
  g = good;
  g.fluids[0].max.x = infinity;
  expectError(g, {"geometry/fluid/water: has a non-positive or non-finite size along x"});
  g = good;
  g.tank.dummyLayers = -1;
  expectError(g, {"geometry/tank: wall layers (2) and dummy layers (-1) must not be negative"});

  // An obstacle reaching out of the tank (through its top), and two obstacles overlapping.
  g = good;
  g.obstacles[0].max.z = 0.2;
  expectError(g, {"geometry/obstacles/block: the obstacle",
                  "is not inside the tank's interior [0, 0.3] x [0, 0.2] x [0, 0.16]"});
  g = good;
  g.obstacles.push_back(box("second", "geometry/obstacles/second", {0.2, 0.1, 0.05}, {0.25, 0.18, 0.12}));
  expectError(g, {"geometry/obstacles/second: overlaps obstacle 'block'", "[0.2, 0.22] x [0.1, 0.15] x [0.05, 0.09]"});
  // Touching is fine: a second block on the first's top.
  g = good;
  g.obstacles.push_back(box("second", "geometry/obstacles/second", {0.1, 0.05, 0.09}, {0.22, 0.15, 0.12}));
  EXPECT_NO_THROW(trimps::checkAndGenerateBoxes(g));

  // Fluid boxes sharing lattice points; touching ones do not.
  g = good;
  g.fluids.push_back(fluid("drop", {0.25, 0.15, 0.1}, {0.28, 0.18, 0.14}));
  expectError(g, {"geometry/fluid/drop: overlaps fluid box 'water'", "(0.255, 0.155, 0.105)"});
  g.fluids.back().min.z = 0.12;
  EXPECT_NO_THROW(trimps::checkAndGenerateBoxes(g));
  // Below the level only: a box over the water's level-cut part does not overlap it.
  g = good;
  g.fluids[0].max.z = 0.16;
  g.fluids[0].level = 0.12;
  g.fluids.push_back(fluid("drop", {0.25, 0.15, 0.13}, {0.28, 0.18, 0.15}));
  EXPECT_NO_THROW(trimps::checkAndGenerateBoxes(g));
  g.fluids.back().min.z = 0.11;
  expectError(g, {"geometry/fluid/drop: overlaps fluid box 'water'"});

  // A fluid box with no fluid particle: in the obstacle, outside the tank, above its level, between points.
  g = good;
  g.fluids[0].min.x = 0.25;  // beside the obstacle
  g.fluids.push_back(fluid("inside", {0.12, 0.07, 0.02}, {0.2, 0.13, 0.08}));
  expectError(g, {"geometry/fluid/inside: holds no fluid particle"});
  g = good;
  g.fluids.push_back(fluid("outside", {0.32, 0.0, 0.0}, {0.4, 0.1, 0.1}));
  expectError(g, {"geometry/fluid/outside: holds no fluid particle"});
  g = good;
  g.fluids[0].level = 0.004;
  expectError(g, {"geometry/fluid/water: holds no fluid particle"});
  g = good;
  g.fluids[0].max.x = 0.004;
  expectError(g, {"geometry/fluid/water: holds no fluid particle"});
  g = good;
  g.fluids[0].level = std::nan("");
  expectError(g, {"geometry/fluid/water: the still-water level is not a number"});

  // Without a tank: a lattice origin that is not finite.
  g = good;
  g.hasTank = false;
  g.origin.y = infinity;
  expectError(g, {"geometry/lattice origin: must be finite"});
}

TEST(BoxGeometry, ACornerFarOutsideTheTankIsRejected) {
  BoxGeometry3D g = obstacleGeometry();
  // A fluid box reaching 0.29 m past a 0.3 m tank: allowed (its outer part is dropped).
  g.fluids[0].max.x = 0.59;
  EXPECT_NO_THROW(trimps::checkBoxGeometryExtent(g));
  EXPECT_NO_THROW(trimps::checkAndGenerateBoxes(g));
  g.fluids[0].max.x = 0.65;
  expectError(g, {"geometry/fluid/water: corner max (0.65, 0.2, 0.12) lies 0.35 m outside the tank's interior "
                  "[0, 0.3] x [0, 0.2] x [0, 0.16], more than its size (0.3 m)"});
  g = obstacleGeometry();
  g.fluids[0].min.z = -300.0;  // metres for centimetres
  expectError(g, {"geometry/fluid/water: corner min", "outside the tank's interior"});
  // Without a tank the domain is the box around the obstacles.
  g = obstacleGeometry();
  g.hasTank = false;
  g.fluids[0] = fluid("water", {0.0, 0.0, 0.0}, {0.1, 0.05, 0.5});
  expectError(g, {"geometry/fluid/water: corner max", "outside the box around the obstacles"});
  g.fluids[0].max.z = 0.2;
  EXPECT_NO_THROW(trimps::checkAndGenerateBoxes(g));
  // Too far from the lattice origin for the lattice to number (the tank is the domain itself).
  g = obstacleGeometry();
  g.tank.max.x = 1.0e15;
  expectError(g, {"geometry/tank: corner max", "too far from the lattice origin (0, 0, 0)"});
}

TEST(BoxGeometry, WithoutATank) {
  // Two obstacles only, on the lattice from a given origin: the fluid box around them keeps what they leave.
  BoxGeometry3D g;
  g.spacing = l0;
  g.origin = {0.005, 0.0, -0.01};
  g.obstacles.push_back(box("a", "geometry/obstacles/a", {0.005, 0.0, -0.01}, {0.065, 0.06, 0.05}));
  g.obstacles.push_back(box("b", "geometry/obstacles/b", {0.105, 0.0, -0.01}, {0.165, 0.06, 0.05}, 1, 0));
  g.fluids.push_back(fluid("water", {0.005, 0.0, -0.01}, {0.165, 0.06, 0.05}));
  const auto p = trimps::checkAndGenerateBoxes(g);
  const Counts n = countsOf(p);
  // 16 x 6 x 6 cells, 6 x 6 x 6 each obstacle. a (2 + 2 layers, none deeper than 2.5 l0): 216 - 2^3 = 208
  // walls and 8 dummies; b (one wall layer): 216 - 4^3 = 152 walls, the rest hollow; the 4 x 6 x 6 between
  // them are fluid.
  EXPECT_EQ(n.fluid, 144);
  EXPECT_EQ(n.wall, 208 + 152);
  EXPECT_EQ(n.dummy, 8);
  EXPECT_DOUBLE_EQ(p[0].x, 0.07);
  EXPECT_DOUBLE_EQ(p[0].y, 0.005);
  EXPECT_DOUBLE_EQ(p[0].z, -0.005);
}

// --- size ---------------------------------------------------------------------------------------

TEST(BoxGeometry, ADamBreakTankIsGeneratedQuickly) {
  // 3.22 x 1 x 1 m at l0 = 2 cm, the water 1.228 x 1 x 0.55 m against the right wall (cell centres
  // from x = 2.01 to 3.21, z below 0.55: 61 x 50 x 27), a 0.161 x 0.403 x 0.161 m block on the
  // floor, off the lattice (8 x 20 x 8 points, none deeper than 4 l0).
  const double h = 0.02;
  BoxGeometry3D g;
  g.spacing = h;
  g.hasTank = true;
  g.tank = box("tank", "geometry/tank", {0.0, 0.0, 0.0}, {3.22, 1.0, 1.0});
  g.obstacles.push_back(box("block", "geometry/obstacles/block", {0.6635, 0.2985, 0.0}, {0.8245, 0.7015, 0.161}));
  g.fluids.push_back({"water", "geometry/fluid/water", {1.992, 0.0, 0.0}, {3.22, 1.0, 0.55}, infinity});
  const auto start = std::chrono::steady_clock::now();
  const auto p = trimps::checkAndGenerateBoxes(g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const trimps::GeometryEstimate estimate = trimps::estimateBoxGeometry(g);
  const Counts n = countsOf(p);
  std::cout << "  " << p.size() << " particles (" << n.fluid << " fluid, " << n.wall << " wall, " << n.dummy
            << " dummy) in " << seconds << " s; estimate " << estimate.particles << " particles, "
            << estimate.latticePoints << " lattice points\n";
  // The tank: 161 x 50 x 50 cells; walls 165 x 54 x 52 - 402500, walls and dummies 169 x 58 x 54 - 402500.
  EXPECT_EQ(n.fluid, 61 * 50 * 27);
  EXPECT_EQ(n.wall + n.dummy, 126808 + 1280);
  EXPECT_GE(estimate.particles, static_cast<double>(p.size()));
  EXPECT_LE(estimate.particles, 1.5 * static_cast<double>(p.size()));
  // Measured: 0.04 to 0.05 s (Release, most of it the first touch of the grid's and the particles'
  // memory) for 1.4 million estimated lattice points; a second per million would be a per-point
  // search over the particles.
  EXPECT_LT(seconds, estimate.latticePoints / 1.0e6);
}

}  // namespace
