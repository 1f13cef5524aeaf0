# General 2D geometry: wall polylines, obstacles and fluid polygons on the l0 lattice (counts,
# spacing, the tank as a polyline, number density at slopes, corners and obstacles, bad input).
trimps_add_gtest(test_geometry
  SOURCES GeometryTest.cpp
  LIBS trimps_driver
  LABELS unit)
