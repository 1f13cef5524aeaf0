# Unit tests of the pressure Poisson system and its solver: the assembled matrix against an
# independent dense construction, its symmetry, definiteness and Dirichlet rows, the
# isolated-cluster rule, CG + MueLu accuracy against a dense direct solve, parameter validation,
# and the sign of the pressure of a compressed block. Run on 1, 2 and 3 ranks (the scenes are built
# replicated, then distributed by DistributedParticles: owned particles plus ghosts, rows = owned
# unknowns, compared with the reference by particle global id); the fixtures of test/operator are
# shared.
set(solver_test_sources PoissonSystemTest.cpp PressureSolverTest.cpp PressureSignTest.cpp)
trimps_add_gtest(test_solver
  SOURCES ${solver_test_sources}
  LIBS trimps_solver
  RANKS 1 2 3 4
  LABELS unit)
target_include_directories(test_solver PRIVATE ${PROJECT_SOURCE_DIR}/test/operator)
set_source_files_properties(${solver_test_sources} PROPERTIES COMPILE_OPTIONS "-Wall;-Wextra")
