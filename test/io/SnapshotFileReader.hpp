//! \file SnapshotFileReader.hpp
//! Reads a snapshot file back with the plain HDF5 C API (serial access, no TriMPS code), for the
//! SnapshotWriter tests: each dataset with its shape and stored type, and the time attribute.
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace trimps_test {

inline std::uint64_t bitsOf(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

//! One dataset of a snapshot, with its shape and stored type.
template <class Value>
struct Dataset {
  std::vector<hsize_t> dims;
  bool fileTypeMatches = false;
  std::vector<Value> values;
};

template <class Value>
Dataset<Value> readDataset(const std::string& path, const char* name, hid_t expectedFileType, hid_t memoryType) {
  Dataset<Value> result;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0) << path;
  if (file < 0) return result;
  const hid_t dataset = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(dataset, 0) << path << ":" << name;
  if (dataset >= 0) {
    const hid_t type = H5Dget_type(dataset);
    result.fileTypeMatches = H5Tequal(type, expectedFileType) > 0;
    H5Tclose(type);
    const hid_t space = H5Dget_space(dataset);
    result.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, result.dims.data(), nullptr);
    result.values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Sclose(space);
    if (!result.values.empty()) {
      EXPECT_GE(H5Dread(dataset, memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, result.values.data()), 0);
    }
    H5Dclose(dataset);
  }
  H5Fclose(file);
  return result;
}

inline double readTimeAttribute(const std::string& path) {
  double time = std::numeric_limits<double>::quiet_NaN();
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0) << path;
  if (file < 0) return time;
  const hid_t attribute = H5Aopen(file, "time", H5P_DEFAULT);
  EXPECT_GE(attribute, 0) << path;
  if (attribute >= 0) {
    EXPECT_GE(H5Aread(attribute, H5T_NATIVE_DOUBLE, &time), 0);
    H5Aclose(attribute);
  }
  H5Fclose(file);
  return time;
}

//! Every dataset of a snapshot file, as documented in SnapshotWriter.hpp, and its time attribute.
struct SnapshotFile {
  Dataset<double> coordinates, velocity, pressure, numberDensity;
  Dataset<int> kind, freeSurface, connectivity;
  Dataset<long long> id;
  double time = std::numeric_limits<double>::quiet_NaN();
};

inline SnapshotFile readSnapshotFile(const std::string& path) {
  SnapshotFile s;
  s.coordinates = readDataset<double>(path, "coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  s.velocity = readDataset<double>(path, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  s.pressure = readDataset<double>(path, "pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  s.numberDensity = readDataset<double>(path, "number_density", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  s.kind = readDataset<int>(path, "kind", H5T_STD_I32LE, H5T_NATIVE_INT);
  s.freeSurface = readDataset<int>(path, "free_surface", H5T_STD_I32LE, H5T_NATIVE_INT);
  s.connectivity = readDataset<int>(path, "connectivity", H5T_STD_I32LE, H5T_NATIVE_INT);
  s.id = readDataset<long long>(path, "id", H5T_STD_I64LE, H5T_NATIVE_LLONG);
  s.time = readTimeAttribute(path);
  return s;
}

}  // namespace trimps_test
