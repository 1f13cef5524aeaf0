//! \file GeometryTest.cpp
//! General 2D geometry: the tank as a wall polyline gives exactly the box generation (checked
//! against an independent copy of the box algorithm and the analytic counts of test/cli), fluid
//! boxes and polygons are filled exactly, every pair of particles is at least l0 apart, and at
//! slopes, corners and an obstacle every deep fluid and surface wall particle sees a full number
//! density (n >= 0.97 n0 at r_e = 3.1 l0); with no dummy layers it does not. Bad geometry is a
//! CaseError naming the key path.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "trimps/case/CaseDescription.hpp"
#include "trimps/case/CaseError.hpp"
#include "trimps/case/CaseSchema.hpp"
#include "trimps/geometry/Geometry.hpp"
#include "trimps/measurement/Sensors.hpp"
#include "trimps/particles/LatticeConstants.hpp"

namespace {

using trimps::ParticleKind;
using trimps::SeedParticle;

constexpr double l0 = 0.01;

Teuchos::Array<double> list(std::initializer_list<double> v) { return Teuchos::Array<double>(v); }

Teuchos::ParameterList baseCase() {
  Teuchos::ParameterList c("trimps");
  c.sublist("particles").set("spacing", l0);
  c.sublist("time").set("end", 0.01).set("dt", 0.001);
  return c;
}

Teuchos::ParameterList tankCase(double width, double height, double fluidWidth, double fluidHeight, int wall = 2,
                                int dummy = 2) {
  Teuchos::ParameterList c = baseCase();
  c.sublist("geometry")
      .sublist("tank")
      .set("x max", width)
      .set("height", height)
      .set("wall layers", wall)
      .set("dummy layers", dummy);
  c.sublist("geometry")
      .sublist("fluid")
      .sublist("water")
      .set("x min", 0.0)
      .set("x max", fluidWidth)
      .set("y min", 0.0)
      .set("y max", fluidHeight);
  return c;
}

std::vector<SeedParticle> generate(const Teuchos::ParameterList& raw) {
  const auto c = trimps::validateCase(raw, "test.yaml");
  return trimps::generateParticles(trimps::readCaseGeometry(c));
}

struct Counts {
  long long fluid = 0, wall = 0, dummy = 0;
};
Counts countsOf(const std::vector<SeedParticle>& p) {
  Counts n;
  for (const auto& s : p) {
    if (s.kind == ParticleKind::Fluid) ++n.fluid;
    else if (s.kind == ParticleKind::Wall) ++n.wall;
    else ++n.dummy;
  }
  return n;
}

// test/cli's expected_counts: one fluid block in a tank.
Counts expectedCounts(long long nxFluid, long long nyFluid, long long nxTank, long long nyTank, long long wall,
                      long long dummy) {
  const long long layers = wall + dummy;
  const long long wallCount = (nxTank + 2 * wall) * (nyTank + wall) - nxTank * nyTank;
  const long long boundary = (nxTank + 2 * layers) * (nyTank + layers) - nxTank * nyTank;
  return {nxFluid * nyFluid, wallCount, boundary - wallCount};
}

// The box generation before general geometry (CaseSetup.cpp), as an independent reference.
std::vector<SeedParticle> referenceBoxes(double x0, double y0, long long columns, long long rows, int wallLayers,
                                         int dummyLayers, long long fi0, long long fi1, long long fj0, long long fj1) {
  std::vector<SeedParticle> seeds;
  for (long long j = fj0; j < fj1; ++j)
    for (long long i = fi0; i < fi1; ++i)
      seeds.push_back({x0 + (i + 0.5) * l0, y0 + (j + 0.5) * l0, ParticleKind::Fluid});
  const long long layers = wallLayers + dummyLayers;
  for (long long j = -layers; j < rows; ++j) {
    for (long long i = -layers; i < columns + layers; ++i) {
      const long long layer = std::max({-1 - i, i - columns, -1 - j});
      if (layer < 0) continue;
      seeds.push_back(
          {x0 + (i + 0.5) * l0, y0 + (j + 0.5) * l0, layer < wallLayers ? ParticleKind::Wall : ParticleKind::Dummy});
    }
  }
  return seeds;
}

double minimumDistance(const std::vector<SeedParticle>& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < p.size(); ++a)
    for (size_t b = a + 1; b < p.size(); ++b) best = std::min(best, std::hypot(p[a].x - p[b].x, p[a].y - p[b].y));
  return best;
}

TEST(Geometry, TankIsThePolylineOfTheBoxGeneration) {
  struct Config {
    double x0, y0;
    long long columns, rows, fluidColumns, fluidRows;
    int wall, dummy;
  };
  for (const Config& k : {Config{0.0, 0.0, 10, 14, 10, 10, 2, 2}, Config{0.0, 0.0, 10, 10, 10, 5, 2, 2},
                          Config{-0.13, 0.07, 17, 9, 6, 4, 1, 0}, Config{0.25, -0.4, 5, 23, 5, 23, 3, 4}}) {
    Teuchos::ParameterList c = baseCase();
    c.sublist("geometry")
        .sublist("tank")
        .set("x min", k.x0)
        .set("y min", k.y0)
        .set("x max", k.x0 + k.columns * l0)
        .set("height", k.rows * l0)
        .set("wall layers", k.wall)
        .set("dummy layers", k.dummy);
    c.sublist("geometry")
        .sublist("fluid")
        .sublist("water")
        .set("x min", k.x0)
        .set("x max", k.x0 + k.fluidColumns * l0)
        .set("y min", k.y0)
        .set("y max", k.y0 + k.fluidRows * l0);
    const auto validated = trimps::validateCase(c, "test.yaml");
    const auto particles = trimps::buildInitialParticles(validated);
    const auto host = trimps::copyToHost(particles);
    const auto reference =
        referenceBoxes(k.x0, k.y0, k.columns, k.rows, k.wall, k.dummy, 0, k.fluidColumns, 0, k.fluidRows);
    ASSERT_EQ(static_cast<size_t>(host.size()), reference.size());
    for (size_t n = 0; n < reference.size(); ++n) {
      ASSERT_EQ(host.position(n, 0), reference[n].x) << n;  // bit for bit
      ASSERT_EQ(host.position(n, 1), reference[n].y) << n;
      ASSERT_EQ(host.kind(n), trimps::kindCode(reference[n].kind)) << n;
      ASSERT_EQ(host.globalId(n), static_cast<long long>(n));
    }
    const Counts got = countsOf(reference),
                 want = expectedCounts(k.fluidColumns, k.fluidRows, k.columns, k.rows, k.wall, k.dummy);
    EXPECT_EQ(got.fluid, want.fluid);
    EXPECT_EQ(got.wall, want.wall);
    EXPECT_EQ(got.dummy, want.dummy);
    EXPECT_GE(minimumDistance(reference), l0 - 1.0e-9);

    // The same tank written as a wall polyline (tank disabled, the lattice at its corner).
    Teuchos::ParameterList w = c;
    const double x1 = k.x0 + k.columns * l0, top = k.y0 + k.rows * l0;
    w.sublist("geometry").sublist("tank").set("enabled", false);
    w.sublist("geometry").set("lattice origin", list({k.x0, k.y0}));
    w.sublist("geometry")
        .sublist("walls")
        .sublist("tank")
        .set("points", list({k.x0, top, k.x0, k.y0, x1, k.y0, x1, top}))
        .set("wall layers", k.wall)
        .set("dummy layers", k.dummy);
    const auto polyline = generate(w);
    ASSERT_EQ(polyline.size(), reference.size());
    for (size_t n = 0; n < reference.size(); ++n) {
      ASSERT_EQ(polyline[n].x, reference[n].x) << n;
      ASSERT_EQ(polyline[n].y, reference[n].y) << n;
      ASSERT_EQ(polyline[n].kind, reference[n].kind) << n;
    }
  }
}

TEST(Geometry, BoxesAndPolygonsFillTheirCells) {
  Teuchos::ParameterList c = tankCase(0.3, 0.3, 0.1, 0.05);
  c.sublist("geometry")
      .sublist("fluid")
      .sublist("drop")
      .set("x min", 0.2)
      .set("x max", 0.25)
      .set("y min", 0.2)
      .set("y max", 0.27);
  // A triangle below a level: cell centres inside the triangle and below y = 0.2.
  c.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("wedge")
      .set("points", list({0.1, 0.0, 0.3, 0.0, 0.3, 0.3}))
      .set("still water level", 0.2);
  const auto p = generate(c);
  long long triangle = 0;
  for (int j = 0; j < 30; ++j)
    for (int i = 10; i < 30; ++i) {
      const double x = (i + 0.5) * l0, y = (j + 0.5) * l0;
      if (y < 0.2 && y < 1.5 * (x - 0.1)) ++triangle;  // the hypotenuse y = 1.5 (x - 0.1)
    }
  EXPECT_EQ(countsOf(p).fluid, 10 * 5 + 5 * 7 + triangle);
  EXPECT_GE(minimumDistance(p), l0 - 1.0e-9);
}

// --- number density ----------------------------------------------------------------------------

struct DensityReport {
  int checked = 0, below = 0;
  double worst = std::numeric_limits<double>::infinity();
};

//! Every fluid particle and surface wall particle (within l0 of a wall face and 1.5 l0 of a fluid
//! particle) deeper than r_e below
//! the level: brute-force n with w = r_e / r - 1 at r_e = 3.1 l0, against 0.97 n0.
DensityReport numberDensity(const Teuchos::ParameterList& raw, double level) {
  const auto c = trimps::validateCase(raw, "test.yaml");
  const auto geometry = trimps::readCaseGeometry(c);
  const auto p = trimps::generateParticles(geometry);
  const auto faces = trimps::geometryFaces(geometry);
  const double re = 3.1 * l0;
  const double n0 = trimps::computeLatticeConstants(2, l0, re).numberDensity;
  EXPECT_GE(minimumDistance(p), l0 - 1.0e-9);
  DensityReport report;
  for (size_t a = 0; a < p.size(); ++a) {
    if (p[a].y > level - re) continue;
    if (p[a].kind == ParticleKind::Dummy) continue;
    if (p[a].kind == ParticleKind::Wall) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& f : faces) {
        const double tx = f.b.x - f.a.x, ty = f.b.y - f.a.y;
        const double t = std::clamp(((p[a].x - f.a.x) * tx + (p[a].y - f.a.y) * ty) / (tx * tx + ty * ty), 0.0, 1.0);
        nearest = std::min(nearest, std::hypot(p[a].x - f.a.x - t * tx, p[a].y - f.a.y - t * ty));
      }
      if (nearest >= l0) continue;
      // ... and next to the fluid (not a tank floor buried under a slope or a step).
      bool wet = false;
      for (const auto& q : p)
        wet = wet || (q.kind == ParticleKind::Fluid && std::hypot(q.x - p[a].x, q.y - p[a].y) < 1.5 * l0);
      if (!wet) continue;
    }
    double n = 0.0;
    for (size_t b = 0; b < p.size(); ++b) {
      if (a == b) continue;
      const double r = std::hypot(p[a].x - p[b].x, p[a].y - p[b].y);
      if (r < re) n += re / r - 1.0;
    }
    ++report.checked;
    report.worst = std::min(report.worst, n / n0);
    if (n < 0.97 * n0) {
      ++report.below;
      if (std::getenv("TRIMPS_GEOMETRY_VERBOSE"))
        std::cout << "  n = " << n / n0 << " n0 at (" << p[a].x << ", " << p[a].y << ") kind "
                  << static_cast<int>(p[a].kind) << "\n";
    }
  }
  return report;
}

Teuchos::ParameterList waterAbove(Teuchos::ParameterList c, double x0, double x1, double y0, double level) {
  // A fluid polygon over everything, trimmed by the walls, below a level well above them.
  c.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("water")
      .set("points", list({x0, y0, x1, y0, x1, level + 0.1, x0, level + 0.1}))
      .set("still water level", level);
  return c;
}

Teuchos::ParameterList slopeCase(double rise, int dummy = 2) {
  Teuchos::ParameterList c = baseCase();
  c.sublist("geometry").sublist("tank").set("x max", 0.6).set("height", 0.5).set("dummy layers", dummy);
  c.sublist("geometry")
      .sublist("walls")
      .sublist("slope")
      .set("points", list({0.1, 0.0, 0.6, rise * 0.5}))
      .set("dummy layers", dummy);
  return waterAbove(c, 0.0, 0.6, 0.0, 0.45);
}

void expectFullDensity(const Teuchos::ParameterList& c, double level, const std::string& what) {
  const DensityReport r = numberDensity(c, level);
  std::cout << "  " << what << ": " << r.checked << " particles checked, smallest n = " << r.worst << " n0\n";
  EXPECT_GT(r.checked, 100) << what;
  EXPECT_EQ(r.below, 0) << what << ": " << r.below << " of " << r.checked << " particles below 0.97 n0 (worst "
                        << r.worst << " n0)";
}

TEST(Geometry, SlopesHaveAFullNumberDensity) {
  expectFullDensity(slopeCase(1.0 / 20.0), 0.45, "slope 1/20");
  expectFullDensity(slopeCase(0.6), 0.45, "slope 0.6 (31 degrees)");
  // 45 degrees, from the floor to the right wall.
  Teuchos::ParameterList c = baseCase();
  c.sublist("geometry").sublist("tank").set("x max", 0.6).set("height", 0.5);
  c.sublist("geometry").sublist("walls").sublist("slope").set("points", list({0.25, 0.0, 0.6, 0.35}));
  expectFullDensity(waterAbove(c, 0.0, 0.6, 0.0, 0.45), 0.45, "slope 45 degrees");
}

TEST(Geometry, CornersHaveAFullNumberDensity) {
  // Closed containers (no tank), fluid inside, every corner submerged: triangles with 30, 45 and
  // 90 degree corners, a pentagon with 135 degree corners; both orientations.
  struct Container {
    std::string name;
    Teuchos::Array<double> points;
    std::string side;
  };
  const std::vector<Container> containers{
      {"right and acute 45", list({0.0, 0.0, 0.4, 0.0, 0.0, 0.4}), "left"},
      {"acute 30", list({0.0, 0.0, 0.0, 0.3, 0.52, 0.0}), "right"},  // clockwise: fluid on the right
      {"obtuse 135", list({0.0, 0.15, 0.15, 0.0, 0.45, 0.0, 0.6, 0.15, 0.6, 0.35, 0.0, 0.35}), "left"},
  };
  for (const auto& k : containers) {
    Teuchos::ParameterList c = baseCase();
    c.sublist("geometry").sublist("tank").set("enabled", false);
    c.sublist("geometry")
        .sublist("walls")
        .sublist("container")
        .set("points", k.points)
        .set("closed", true)
        .set("fluid side", k.side);
    c.sublist("geometry")
        .sublist("fluid polygons")
        .sublist("water")
        .set("points", list({-0.1, -0.1, 0.7, -0.1, 0.7, 0.5, -0.1, 0.5}));
    expectFullDensity(c, std::numeric_limits<double>::infinity(), k.name);
  }
  // An open step: a bottom with an up-step (concave and convex right angles on the fluid side).
  Teuchos::ParameterList c = baseCase();
  c.sublist("geometry").sublist("tank").set("x max", 0.6).set("height", 0.4);
  c.sublist("geometry").sublist("walls").sublist("step").set("points", list({0.3, 0.0, 0.3, 0.1, 0.6, 0.1}));
  expectFullDensity(waterAbove(c, 0.0, 0.6, 0.0, 0.35), 0.35, "step");
}

TEST(Geometry, ObstacleMoundHasAFullNumberDensity) {
  Teuchos::ParameterList c = baseCase();
  c.sublist("geometry").sublist("tank").set("x max", 0.8).set("height", 0.4);
  const auto mound = list({0.15, 0.0, 0.65, 0.0, 0.45, 0.02, 0.35, 0.02});  // 1/10 slopes, flat crest
  c.sublist("geometry").sublist("obstacles").sublist("mound").set("points", mound);
  c.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("water")
      .set("points", list({0.0, 0.0, 0.15, 0.0, 0.35, 0.02, 0.45, 0.02, 0.65, 0.0, 0.8, 0.0, 0.8, 0.4, 0.0, 0.4}))
      .set("still water level", 0.3);
  expectFullDensity(c, 0.3, "mound");
  // A taller obstacle in the water: a block with a 45 degree roof.
  Teuchos::ParameterList d = baseCase();
  d.sublist("geometry").sublist("tank").set("x max", 0.8).set("height", 0.4);
  d.sublist("geometry")
      .sublist("obstacles")
      .sublist("house")
      .set("points", list({0.3, 0.1, 0.5, 0.1, 0.5, 0.2, 0.4, 0.3, 0.3, 0.2}));
  d.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("water")
      .set("points", list({0.0, 0.0, 0.8, 0.0, 0.8, 0.1, 0.3, 0.1, 0.3, 0.2, 0.4,
                           0.3, 0.5, 0.2, 0.5, 0.1, 0.8, 0.1, 0.8, 0.4, 0.0, 0.4}))
      .set("still water level", 0.37);
  // That polygon touches itself along y = 0.1 (x 0.5 to 0.8): rejected; use two polygons instead.
  EXPECT_THROW(trimps::validateCase(d, "test.yaml"), trimps::CaseError);
  d.sublist("geometry").remove("fluid polygons");
  d.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("left")
      .set("points", list({0.0, 0.0, 0.8, 0.0, 0.8, 0.1, 0.5, 0.1, 0.3, 0.1, 0.3, 0.2, 0.4, 0.3, 0.4, 0.4, 0.0, 0.4}))
      .set("still water level", 0.37);
  d.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("right")
      .set("points", list({0.5, 0.1, 0.8, 0.1, 0.8, 0.4, 0.4, 0.4, 0.4, 0.3, 0.5, 0.2}))
      .set("still water level", 0.37);
  expectFullDensity(d, 0.37, "house");
}

TEST(Geometry, TheDensityCheckFailsWithoutDummyLayers) {
  const DensityReport r = numberDensity(slopeCase(0.6, 0), 0.45);
  EXPECT_GT(r.below, 0) << "worst " << r.worst;
}

// --- faces and sensors ---------------------------------------------------------------------------

TEST(Geometry, FacesOfSlopesAndObstacles) {
  Teuchos::ParameterList c = slopeCase(1.0);  // 45 degrees, 0.1 to 0.6
  c.sublist("geometry").sublist("obstacles").sublist("rock").set("points", list({0.03, 0.2, 0.06, 0.2, 0.06, 0.23}));
  c.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("water")
      .set("points", list({0.0, 0.0, 0.6, 0.0, 0.6, 0.1, 0.0, 0.1}));
  const auto validated = trimps::validateCase(c, "test.yaml");
  const auto faces = trimps::wallFaces(trimps::readCaseGeometry(validated));
  ASSERT_EQ(faces.size(), 3u + 1u + 3u);
  EXPECT_EQ(faces[0].name, "left");
  EXPECT_EQ(faces[3].name, "slope segment 0");
  EXPECT_NEAR(faces[3].nx, std::sqrt(0.5), 1e-12);  // below-right of the slope: into the wall
  EXPECT_NEAR(faces[3].ny, -std::sqrt(0.5), 1e-12);
  EXPECT_EQ(faces[4].name, "rock edge 0");
  EXPECT_NEAR(faces[4].nx, 0.0, 1e-12);  // the bottom edge of a counter-clockwise obstacle: up, inside
  EXPECT_NEAR(faces[4].ny, 1.0, 1e-12);
  // A pressure sensor on the slope.
  c.sublist("pressure sensors").sublist("p").set("x", 0.35).set("y", 0.25).set("radius", 0.03);
  const auto v2 = trimps::validateCase(c, "test.yaml");
  const auto host = trimps::copyToHost(trimps::buildInitialParticles(v2));
  trimps::Sensors sensors(trimps::describeCase(c, "test.yaml").sensors);
  EXPECT_EQ(sensors.pressureSensors().at(0).face, "slope segment 0");
}

// A force sensor on a slope averages the staircase of surface-layer wall particles (within l0
// behind the face): their number per length depends on how the lattice meets the line (1/l0 on a
// generic slope, sqrt(2)/l0 at 45 degrees where two diagonal rows fall in the band, more where the tank
// floor's top layer lies
// buried within l0 under a gentle slope's toe), and each carries the segment's length over their number.
TEST(Geometry, ForceSensorOnASlopeCoversItsSurfaceLayer) {
  for (double rise : {1.0 / 20.0, 0.6, 1.0}) {
    Teuchos::ParameterList c = slopeCase(rise);
    const double x0 = 0.2, x1 = 0.5;
    c.sublist("force sensors")
        .sublist("f")
        .set("x0", x0)
        .set("y0", rise * (x0 - 0.1))
        .set("x1", x1)
        .set("y1", rise * (x1 - 0.1));
    const auto validated = trimps::validateCase(c, "test.yaml");
    const auto host = trimps::copyToHost(trimps::buildInitialParticles(validated));
    trimps::Sensors sensors(trimps::describeCase(c, "test.yaml").sensors);
    const auto& f = sensors.forceSensors().at(0);
    const double length = std::hypot(x1 - x0, rise * (x1 - x0));
    EXPECT_EQ(f.face, "slope segment 0");
    const double perSpacing = length / l0 / static_cast<double>(f.wallParticles.size());
    std::cout << "  slope " << rise << ": " << f.wallParticles.size() << " surface particles, " << perSpacing
              << " l0 of face each\n";
    EXPECT_GE(perSpacing, 0.5) << "slope " << rise;
    EXPECT_LE(perSpacing, std::sqrt(2.0) * 1.05) << "slope " << rise;
    EXPECT_DOUBLE_EQ(f.lengthPerParticle, length / static_cast<double>(f.wallParticles.size()));
    for (long long id : f.wallParticles) {  // surface wall particles on the segment, nothing else
      int i = 0;
      while (host.globalId(i) != id) ++i;
      EXPECT_EQ(host.kind(i), trimps::kindCode(trimps::ParticleKind::Wall));
      const double along = ((host.position(i, 0) - 0.1) + rise * host.position(i, 1)) / std::hypot(1.0, rise);
      EXPECT_GE(along, (x0 - 0.1) * std::hypot(1.0, rise) - 1e-9);
      EXPECT_LE(along, (x1 - 0.1) * std::hypot(1.0, rise) + 1e-9);
    }
  }
}

// An obstacle inside a fluid region takes its lattice points; the water fills around it.
TEST(Geometry, FluidFillsAroundAnObstacle) {
  Teuchos::ParameterList c = tankCase(0.3, 0.3, 0.3, 0.2);
  const Teuchos::Array<double> rock = list({0.1, 0.0, 0.2, 0.0, 0.15, 0.08});
  c.sublist("geometry").sublist("obstacles").sublist("rock").set("points", rock);
  const auto validated = trimps::validateCase(c, "test.yaml");
  const auto host = trimps::copyToHost(trimps::buildInitialParticles(validated));
  int fluid = 0, inside = 0;
  for (int i = 0; i < host.size(); ++i) {
    if (host.kind(i) != trimps::kindCode(trimps::ParticleKind::Fluid)) continue;
    ++fluid;
    // Inside the triangle (0.1, 0) - (0.2, 0) - (0.15, 0.08)?
    const double x = host.position(i, 0), y = host.position(i, 1);
    if (y > 0.0 && y < 0.08 * (1.0 - std::abs(x - 0.15) / 0.05)) ++inside;
  }
  EXPECT_EQ(inside, 0) << "fluid particles inside the obstacle";
  // The block's 30 x 20 cells, less those the triangle (area 0.004 m^2 = 40 cells) covers, to within
  // the cells its edges cut.
  EXPECT_NEAR(fluid, 600 - 40, 12);
}

// --- bad geometry ----------------------------------------------------------------------------------

void expectError(const Teuchos::ParameterList& c, const std::vector<std::string>& contains) {
  try {
    trimps::validateCase(c, "test.yaml");
    ADD_FAILURE() << "no CaseError; expected one with " << contains.front();
  } catch (const trimps::CaseError& e) {
    const std::string what = e.what();
    for (const auto& text : contains) EXPECT_NE(what.find(text), std::string::npos) << what << "\n  lacks: " << text;
  }
}

Teuchos::ParameterList withWall(Teuchos::Array<double> points, bool closed = false) {
  Teuchos::ParameterList c = tankCase(0.3, 0.3, 0.1, 0.1);
  c.sublist("geometry").sublist("walls").sublist("w").set("points", points).set("closed", closed);
  return c;
}

TEST(Geometry, BadGeometryIsRejected) {
  const std::string w = "trimps/geometry/walls/w/points";
  expectError(withWall(list({0.1, 0.1})), {w, "at least 2 points"});
  expectError(withWall(list({0.1, 0.1, 0.2})), {w, "odd number of coordinates"});
  expectError(withWall(list({0.1, 0.1, 0.2, 0.2, 0.2, 0.2})), {w, "zero-length segment", "(0.2, 0.2)"});
  expectError(withWall(list({0.1, 0.1, 0.2, 0.1}), true), {w, "at least 3 points"});
  expectError(withWall(list({0.1, 0.1, 0.2, 0.2, 0.2, 0.1, 0.1, 0.2}), true), {w, "intersects itself"});
  expectError(withWall(list({0.1, 0.1, 0.2, 0.2, 0.15, 0.15})), {w, "folds back", "(0.2, 0.2)"});
  // Collinear vertices (zero area) fold back on themselves first.
  expectError(withWall(list({0.1, 0.1, 0.2, 0.2, 0.3, 0.3}), true), {w, "folds back"});
  expectError(withWall(list({0.1, std::nan(""), 0.2, 0.2})), {w, "must be finite"});
  expectError(withWall(list({0.1, 0.1, 0.2, 0.1, 0.2, 0.2, 0.1, 0.2, 0.1, 0.1}), true),
              {w, "zero-length segment", "do not repeat the first point"});

  Teuchos::ParameterList o = tankCase(0.3, 0.3, 0.1, 0.1);
  o.sublist("geometry").sublist("obstacles").sublist("a").set("points", list({0.15, 0.15, 0.25, 0.15, 0.25, 0.25}));
  o.sublist("geometry")
      .sublist("obstacles")
      .sublist("b")
      .set("points", list({0.2, 0.1, 0.28, 0.1, 0.28, 0.2, 0.2, 0.2}));
  expectError(o, {"trimps/geometry/obstacles/b", "overlaps obstacle 'a'"});
  Teuchos::ParameterList o2 = tankCase(0.3, 0.3, 0.1, 0.1);
  o2.sublist("geometry").sublist("obstacles").sublist("a").set("points", list({0.15, 0.15, 0.25, 0.15, 0.25, 0.25}));
  o2.sublist("geometry").sublist("obstacles").sublist("b").set("points", list({0.15, 0.15, 0.25, 0.15, 0.25, 0.25}));
  expectError(o2, {"trimps/geometry/obstacles/b", "overlaps obstacle 'a'"});

  Teuchos::ParameterList f = tankCase(0.3, 0.3, 0.1, 0.1);
  f.sublist("geometry").sublist("fluid polygons").sublist("p").set("points", list({0.05, 0.05, 0.2, 0.05, 0.2, 0.2}));
  expectError(f, {"trimps/geometry/fluid polygons/p", "overlaps fluid block 'water'"});
  Teuchos::ParameterList f3 = tankCase(0.3, 0.3, 0.1, 0.1);
  // Upwards, fluid on the left (x < 0.2): everything right of it is behind the wall.
  f3.sublist("geometry")
      .sublist("walls")
      .sublist("dam")
      .set("points", list({0.2, 0.0, 0.2, 0.3}))
      .set("fluid side", "left");
  f3.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("behind")
      .set("points", list({0.22, 0.0, 0.3, 0.0, 0.3, 0.1}));
  expectError(f3, {"trimps/geometry/fluid polygons/behind", "holds no fluid particle"});
  Teuchos::ParameterList f4 = tankCase(0.3, 0.3, 0.1, 0.1);
  f4.sublist("geometry")
      .sublist("fluid polygons")
      .sublist("bow")
      .set("points", list({0.15, 0.15, 0.25, 0.25, 0.25, 0.15, 0.15, 0.25}));
  expectError(f4, {"trimps/geometry/fluid polygons/bow/points", "intersects itself"});

  Teuchos::ParameterList none = baseCase();
  none.sublist("geometry").sublist("tank").set("enabled", false);
  none.sublist("geometry")
      .sublist("fluid")
      .sublist("water")
      .set("x min", 0.0)
      .set("x max", 0.1)
      .set("y min", 0.0)
      .set("y max", 0.1);
  expectError(none, {"trimps/geometry", "has no wall"});
  Teuchos::ParameterList dry = baseCase();
  dry.sublist("geometry").sublist("tank").set("x max", 0.1).set("height", 0.1);
  expectError(dry, {"trimps/geometry", "has no fluid"});
  Teuchos::ParameterList origin = withWall(list({0.1, 0.1, 0.2, 0.2}));
  origin.sublist("geometry").sublist("tank").set("enabled", false);
  origin.sublist("geometry").set("lattice origin", list({0.0}));
  expectError(origin, {"trimps/geometry/lattice origin", "two coordinates"});
  Teuchos::ParameterList text = tankCase(0.3, 0.3, 0.1, 0.1);
  text.sublist("geometry").sublist("walls").sublist("w").set("points", std::string("a line"));
  expectError(text, {w, "expected a list of real numbers"});
}

TEST(Geometry, ListsFromTextAndOverrides) {
  Teuchos::ParameterList c = tankCase(0.3, 0.3, 0.1, 0.1);
  trimps::applyOverride(c, "geometry/walls/w/points=[0.1, 0.2, 0.3, 0.2]");
  const auto v = trimps::validateCase(c, "test.yaml");
  const auto& points = v.sublist("geometry").sublist("walls").sublist("w").get<Teuchos::Array<double>>("points");
  ASSERT_EQ(points.size(), 4);
  EXPECT_EQ(points[1], 0.2);
  EXPECT_THROW(trimps::applyOverride(c, "geometry/walls/w/points=0.1, 0.2"), trimps::CaseError);
  // Integer lists (YAML [0, 0, 1, 1]) are accepted as reals (in a tank they do not lie far outside of).
  Teuchos::ParameterList d = tankCase(2.0, 2.0, 0.1, 0.1);
  d.sublist("geometry").sublist("walls").sublist("w").set("points", Teuchos::Array<int>({1, 1, 2, 1}));
  EXPECT_NO_THROW(trimps::validateCase(d, "test.yaml"));
}

TEST(Geometry, WallsOnlyCase) {
  // No tank: a closed container on a lattice from a given origin, with a fluid box.
  Teuchos::ParameterList c = baseCase();
  c.sublist("geometry").sublist("tank").set("enabled", false);
  c.sublist("geometry").set("lattice origin", list({0.005, 0.0}));
  c.sublist("geometry")
      .sublist("walls")
      .sublist("box")
      .set("points", list({0.005, 0.0, 0.205, 0.0, 0.205, 0.2, 0.005, 0.2}))
      .set("closed", true);
  c.sublist("geometry")
      .sublist("fluid")
      .sublist("water")
      .set("x min", 0.005)
      .set("x max", 0.205)
      .set("y min", 0.0)
      .set("y max", 0.1);
  const auto p = generate(c);
  const Counts n = countsOf(p);
  EXPECT_EQ(n.fluid, 20 * 10);
  // A closed 20 x 20 box: 4 layers all round, corners filled.
  EXPECT_EQ(n.wall + n.dummy, 28 * 28 - 20 * 20);
  EXPECT_EQ(n.wall, 24 * 24 - 20 * 20);
  EXPECT_GE(minimumDistance(p), l0 - 1.0e-9);
  // Off the lattice: a box edge not a whole number of spacings from the origin.
  c.sublist("geometry").sublist("fluid").sublist("water").set("x min", 0.0);
  expectError(c, {"trimps/geometry/fluid/water/x min", "not a whole number of spacings"});
}

// The estimate that refuses a case too large before generating it: never below the count made, and
// within a factor 2 of it, on a tank, slopes, an obstacle, fluid polygons and a walls-only box.
TEST(Geometry, EstimateBoundsTheParticlesMade) {
  Teuchos::ParameterList obstacle = tankCase(0.3, 0.3, 0.3, 0.2);
  obstacle.sublist("geometry")
      .sublist("obstacles")
      .sublist("rock")
      .set("points", list({0.1, 0.0, 0.2, 0.0, 0.15, 0.08}));
  Teuchos::ParameterList walls = baseCase();
  walls.sublist("geometry").sublist("tank").set("enabled", false);
  walls.sublist("geometry")
      .sublist("walls")
      .sublist("box")
      .set("points", list({0.0, 0.0, 0.2, 0.0, 0.2, 0.2, 0.0, 0.2}))
      .set("closed", true);
  walls.sublist("geometry")
      .sublist("fluid")
      .sublist("water")
      .set("x min", 0.0)
      .set("x max", 0.2)
      .set("y min", 0.0)
      .set("y max", 0.1);
  const std::vector<std::pair<std::string, Teuchos::ParameterList>> cases = {
      {"tank", tankCase(0.5, 0.4, 0.2, 0.3)},
      {"thick walls", tankCase(0.3, 0.3, 0.1, 0.1, 3, 4)},
      {"slope", slopeCase(0.4)},
      {"steep slope", slopeCase(1.5)},
      {"obstacle", obstacle},
      {"walls only", walls}};
  for (const auto& [name, raw] : cases) {
    const auto geometry = trimps::readCaseGeometry(trimps::validateCase(raw, "test.yaml"));
    const double made = static_cast<double>(trimps::generateParticles(geometry).size());
    const trimps::GeometryEstimate estimate = trimps::estimateGeometry(geometry);
    EXPECT_GE(estimate.particles, made) << name;
    EXPECT_LE(estimate.particles, 2.0 * made) << name;
    EXPECT_GE(estimate.latticePoints, estimate.particles) << name;
  }
  // A coordinate that is not finite gives an infinite estimate, which no limit admits.
  auto geometry = trimps::readCaseGeometry(trimps::validateCase(tankCase(0.3, 0.3, 0.1, 0.1), "test.yaml"));
  geometry.fluids.front().polygon[1].x = std::nan("");
  EXPECT_FALSE(trimps::estimateGeometry(geometry).particles <= 1.0e300);
}

TEST(Geometry, AVertexFarOutsideTheTankIsRejected) {
  Teuchos::ParameterList c = tankCase(0.3, 0.3, 0.1, 0.1);
  // 0.29 m outside a 0.3 m tank: allowed (a wall may reach out of the tank).
  c.sublist("geometry").sublist("obstacles").sublist("near").set("points", list({0.5, 0.1, 0.55, 0.1, 0.52, 0.3}));
  EXPECT_NO_THROW(trimps::checkGeometryExtent(trimps::readCaseGeometry(trimps::validateCase(c, "test.yaml"))));
  c.sublist("geometry").sublist("obstacles").sublist("near").set("points", list({0.5, 0.1, 0.55, 0.1, 0.65, 0.3}));
  expectError(c, {"trimps/geometry/obstacles/near/points", "vertex 2 (0.65, 0.3)",
                  "lies 0.35 m outside the tank's "
                  "interior [0, 0.3] x [0, 0.3], more than its size (0.3 m)"});
}

}  // namespace
