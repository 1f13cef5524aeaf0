# Unit tests of the operator layer: the MPS operators on lattices (exactness for low-order
# polynomials), on disordered particles (momentum conservation, bounded error) and against
# brute-force sums. LatticeFixtures.hpp builds the particle clouds (also used by test/solver).
set(operator_test_sources
  LaplacianTest.cpp PressureGradientTest.cpp PoissonSourceTest.cpp NumberDensityTest.cpp
  CollisionTest.cpp ExplicitUpdateTest.cpp GradientCorrectionTest.cpp
  HigherOrderLaplacianTest.cpp ErrorCompensationTest.cpp ThreeDimensionsTest.cpp
  SurfaceAsymmetryTest.cpp DynamicStabilizationTest.cpp ParticleShiftingTest.cpp)
trimps_add_gtest(test_operator
  SOURCES ${operator_test_sources}
  LIBS trimps_operator
  LABELS unit)
set_source_files_properties(${operator_test_sources} PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra")
