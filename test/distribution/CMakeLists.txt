# The distribution layer on 1, 2 and 3 ranks: decomposition, migration, ghosts, halo refresh,
# output ordering, agreement on failure.
trimps_add_gtest(test_distribution
  SOURCES DistributionTest.cpp
  LIBS trimps_distribution
  RANKS 1 2 3
  LABELS unit)
