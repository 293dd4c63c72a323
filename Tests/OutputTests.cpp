// Output layer: JSON builder, atomic file replacement and the HDF5 writer (read back with the C API).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "IO/AtomicFile.h"
#include "IO/Hdf5Writer.h"
#include "IO/JsonWriter.h"
#include "Base/ParticleStore.h"

namespace dpm {
namespace {

std::string scratchPath(const std::string& name) {
  return ::testing::TempDir() + "dpm_output_" + std::to_string(::getpid()) + "_" + name;
}

bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(JsonObject, EscapesStrings) {
  JsonObject json;
  json.set("text", std::string("say \"hi\"\\\n\t\x01 end"));
  EXPECT_EQ(json.str(0), "{\"text\":\"say \\\"hi\\\"\\\\\\n\\t\\u0001 end\"}");
  EXPECT_EQ(jsonString("a/b\r\b\f"), "\"a/b\\r\\b\\f\"");
}

TEST(JsonObject, DoublesRoundTripBitForBit) {
  const std::vector<double> values{0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, std::nextafter(1.0, 2.0),
                                   std::numeric_limits<double>::denorm_min()};
  for (const double value : values) {
    const std::string text = jsonNumber(value);
    const double parsed = std::strtod(text.c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&parsed, &value, sizeof value), 0) << text;
  }
  EXPECT_EQ(jsonNumber(0.1), "0.1");  // the shortest text that reads back exactly
  EXPECT_EQ(jsonNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(jsonNumber(2.0), "2");
}

TEST(JsonObject, ReplacingKeyKeepsOrder) {
  JsonObject json;
  json.set("a", 1).set("b", "two").set("c", true);
  json.set("a", 3.5);
  EXPECT_TRUE(json.has("b"));
  EXPECT_FALSE(json.has("d"));
  EXPECT_EQ(json.size(), 3u);
  EXPECT_EQ(json.str(0), "{\"a\":3.5,\"b\":\"two\",\"c\":true}");
}

TEST(JsonObject, NonFiniteIsNullAndIntegersAreExact) {
  JsonObject json;
  json.set("nan", std::nan(""))
      .set("inf", std::numeric_limits<double>::infinity())
      .set("list", std::vector<double>{1.5, -std::numeric_limits<double>::infinity()})
      .set("big", std::uint64_t{18446744073709551615ull})
      .set("count", std::size_t{7})
      .set("negative", -42LL);
  EXPECT_EQ(json.str(0),
            "{\"nan\":null,\"inf\":null,\"list\":[1.5,null],\"big\":18446744073709551615,\"count\":7,"
            "\"negative\":-42}");
}

TEST(JsonObject, PrettyPrintsNestedObjects) {
  JsonObject inner;
  inner.set("x", 1);
  JsonObject json;
  json.set("inner", inner).set("empty", JsonObject()).set("v", std::vector<double>{1, 2});
  EXPECT_EQ(json.str(), "{\n  \"inner\": {\n    \"x\": 1\n  },\n  \"empty\": {},\n  \"v\": [1, 2]\n}\n");
}

TEST(AtomicFile, WritesContentAndLeavesNoTmp) {
  const std::string path = scratchPath("atomic.json");
  writeFileAtomically(path, "first");
  writeFileAtomically(path, "{\"second\": 2}\n");
  EXPECT_EQ(readFile(path), "{\"second\": 2}\n");
  EXPECT_FALSE(fileExists(path + ".tmp"));
  std::remove(path.c_str());
}

TEST(AtomicFile, ThrowsForMissingFolder) {
  const std::string path = scratchPath("no_such_folder/file.json");
  try {
    writeFileAtomically(path, "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_folder/file.json"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fileExists(path + ".tmp"));
}

// --- HDF5 read-back helpers (C API) ---

std::vector<hsize_t> datasetDims(hid_t file, const std::string& path) {
  const hid_t dataset = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(dataset, 0) << path;
  const hid_t space = H5Dget_space(dataset);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(dataset);
  return dims;
}

template <class T>
std::vector<T> readDataset(hid_t file, const std::string& path, hid_t memoryType, std::size_t count) {
  std::vector<T> values(count);
  const hid_t dataset = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(H5Dread(dataset, memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << path;
  H5Dclose(dataset);
  return values;
}

template <class T>
T readAttribute(hid_t file, const std::string& object, const std::string& name, hid_t memoryType) {
  T value{};
  const hid_t attribute = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(H5Aread(attribute, memoryType, &value), 0) << object << ":" << name;
  H5Aclose(attribute);
  return value;
}

std::string readStringAttribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t attribute = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attribute);
  EXPECT_TRUE(H5Tis_variable_str(type) > 0);
  EXPECT_EQ(H5Tget_cset(type), H5T_CSET_UTF8);
  char* text = nullptr;
  H5Aread(attribute, type, &text);
  const std::string value = text != nullptr ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attribute);
  return value;
}

ParticleStore threeParticles(double shift) {
  ParticleStore store;
  for (int i = 0; i < 3; ++i)
    store.add(Vec3(i + shift, 2.0 * i, -0.5 * i), Vec3(0.1 * i, shift, 3.0), 0.01 * (i + 1), 2500.0,
              static_cast<std::uint32_t>(i % 2), Vec3(i, -i, 0.25));
  return store;
}

TEST(Hdf5Writer, WritesSnapshotsSeriesAndAttributes) {
  const std::string path = scratchPath("out.h5");
  const std::vector<std::string> columns{"time", "kinetic", "rotational", "gravitational"};
  const ParticleStore first = threeParticles(0.0);
  ParticleStore second = threeParticles(1.0);
  second.id = {7, 8, 1ull << 40};
  {
    Hdf5Writer writer(path);
    writer.setAttribute("/", "code", "PowderDPM");
    writer.setAttribute("/parameters", "timeStep", 1.25e-6);
    writer.setAttribute("/parameters", "steps", 123456789012LL);
    writer.setAttribute("/parameters", "timeStep", 2.5e-6);  // replaces
    writer.setAttribute("/parameters", "species", std::size_t{2});
    writer.setAttribute("/parameters", "seed", -17);
    writer.writeSnapshot(0.0, first);
    writer.writeSnapshot(0.125, second);
    for (int row = 0; row < 4; ++row) writer.appendSeries("energy", columns, {0.1 * row, 1.0 + row, 2.0, -3.0 * row});
    EXPECT_THROW(writer.appendSeries("energy", {"time", "kinetic"}, {1.0, 2.0}), std::runtime_error);
    writer.writeArray("/analysis/rdf", {1, 2, 3, 4, 5, 6}, {2, 3});
    writer.writeArray("/analysis/rdf", {9, 8}, {2});  // replaces
    EXPECT_THROW(writer.writeArray("/analysis/bad", {1, 2, 3}, {2}), std::runtime_error);
    EXPECT_EQ(writer.snapshotCount(), 2u);
    writer.flush();
    writer.close();
    EXPECT_FALSE(writer.isOpen());
  }

  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(readStringAttribute(file, "/", "code"), "PowderDPM");
  EXPECT_EQ(readAttribute<double>(file, "/parameters", "timeStep", H5T_NATIVE_DOUBLE), 2.5e-6);
  EXPECT_EQ(readAttribute<long long>(file, "/parameters", "steps", H5T_NATIVE_LLONG), 123456789012LL);
  EXPECT_EQ(readAttribute<long long>(file, "/parameters", "species", H5T_NATIVE_LLONG), 2);
  EXPECT_EQ(readAttribute<long long>(file, "/parameters", "seed", H5T_NATIVE_LLONG), -17);

  const ParticleStore* stores[2] = {&first, &second};
  for (int s = 0; s < 2; ++s) {
    const std::string group = s == 0 ? "/snapshots/000000/" : "/snapshots/000001/";
    const ParticleStore& store = *stores[s];
    EXPECT_EQ(readAttribute<double>(file, group, "time", H5T_NATIVE_DOUBLE), s == 0 ? 0.0 : 0.125);
    EXPECT_EQ(readAttribute<long long>(file, group, "particles", H5T_NATIVE_LLONG), 3);
    EXPECT_EQ(datasetDims(file, group + "position"), (std::vector<hsize_t>{3, 3}));
    EXPECT_EQ(datasetDims(file, group + "angular_velocity"), (std::vector<hsize_t>{3, 3}));
    EXPECT_EQ(datasetDims(file, group + "radius"), (std::vector<hsize_t>{3}));
    const auto position = readDataset<double>(file, group + "position", H5T_NATIVE_DOUBLE, 9);
    const auto velocity = readDataset<double>(file, group + "velocity", H5T_NATIVE_DOUBLE, 9);
    const auto angular = readDataset<double>(file, group + "angular_velocity", H5T_NATIVE_DOUBLE, 9);
    const auto diameter = readDataset<double>(file, group + "diameter", H5T_NATIVE_DOUBLE, 3);
    const auto mass = readDataset<double>(file, group + "mass", H5T_NATIVE_DOUBLE, 3);
    const auto species = readDataset<std::uint32_t>(file, group + "species", H5T_NATIVE_UINT32, 3);
    const auto id = readDataset<std::uint64_t>(file, group + "id", H5T_NATIVE_UINT64, 3);
    EXPECT_EQ(readDataset<double>(file, group + "radius", H5T_NATIVE_DOUBLE, 3), store.radius);
    EXPECT_EQ(mass, store.mass);
    EXPECT_EQ(species, store.species);
    EXPECT_EQ(id, store.id);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(diameter[i], 2.0 * store.radius[i]);
      for (std::size_t c = 0; c < 3; ++c) {
        EXPECT_EQ(position[3 * i + c], store.position[i][c]);
        EXPECT_EQ(velocity[3 * i + c], store.velocity[i][c]);
        EXPECT_EQ(angular[3 * i + c], store.angularVelocity[i][c]);
      }
    }
  }
  EXPECT_EQ(readDataset<std::uint64_t>(file, "/snapshots/000001/id", H5T_NATIVE_UINT64, 3)[2], 1ull << 40);

  EXPECT_EQ(datasetDims(file, "/series/energy"), (std::vector<hsize_t>{4, 4}));
  EXPECT_EQ(readStringAttribute(file, "/series/energy", "columns"), "time,kinetic,rotational,gravitational");
  const auto energy = readDataset<double>(file, "/series/energy", H5T_NATIVE_DOUBLE, 16);
  for (int row = 0; row < 4; ++row) {
    EXPECT_EQ(energy[4 * row + 0], 0.1 * row);
    EXPECT_EQ(energy[4 * row + 1], 1.0 + row);
    EXPECT_EQ(energy[4 * row + 2], 2.0);
    EXPECT_EQ(energy[4 * row + 3], -3.0 * row);
  }
  EXPECT_EQ(datasetDims(file, "/analysis/rdf"), (std::vector<hsize_t>{2}));
  EXPECT_EQ(readDataset<double>(file, "/analysis/rdf", H5T_NATIVE_DOUBLE, 2), (std::vector<double>{9, 8}));
  EXPECT_EQ(H5Fget_obj_count(file, H5F_OBJ_ALL), 1);
  H5Fclose(file);
  std::remove(path.c_str());
}

TEST(Hdf5Writer, EmptySnapshotHasZeroRows) {
  const std::string path = scratchPath("empty.h5");
  {
    Hdf5Writer writer(path);
    writer.writeSnapshot(1.5, ParticleStore());
    EXPECT_EQ(writer.snapshotCount(), 1u);
  }  // destructor closes
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(datasetDims(file, "/snapshots/000000/position"), (std::vector<hsize_t>{0, 3}));
  EXPECT_EQ(datasetDims(file, "/snapshots/000000/id"), (std::vector<hsize_t>{0}));
  EXPECT_EQ(readAttribute<long long>(file, "/snapshots/000000", "particles", H5T_NATIVE_LLONG), 0);
  EXPECT_EQ(readAttribute<double>(file, "/snapshots/000000", "time", H5T_NATIVE_DOUBLE), 1.5);
  H5Fclose(file);
  std::remove(path.c_str());
}

TEST(Hdf5Writer, ThrowsNamingUnwritablePath) {
  const std::string path = scratchPath("missing_dir/out.h5");
  try {
    Hdf5Writer writer(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("missing_dir/out.h5"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace dpm
