# The case layer's own tests (the schema and validation are exercised end to end in test/cli).
trimps_add_gtest(test_case_yaml_reader
  SOURCES YamlCaseReaderTest.cpp
  LIBS trimps_case
  LABELS unit)
# The reader is internal to the case layer (packages/case/src); the test compares it with Teuchos'
# reader on every case file under examples/ and test/.
target_include_directories(test_case_yaml_reader PRIVATE ${PROJECT_SOURCE_DIR}/packages/case/src)
target_compile_definitions(test_case_yaml_reader PRIVATE TRIMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# 3D cases: the box geometry, the cubic lattice's constants, probes in 3D, the example, and the
# errors of the dimension (3D keys in 2D, 2D-only keys and sections in 3D, the particle budget).
trimps_add_gtest(test_case_3d
  SOURCES Case3DTest.cpp
  LIBS trimps_case
  LABELS unit)
target_compile_definitions(test_case_3d PRIVATE TRIMPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
