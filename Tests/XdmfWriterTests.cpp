// The XDMF file: well-formed XML whose every HDF5 reference exists in the file with the stated
// dimensions (ParaView's pvpython is not available here, so this checks the file's structure).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "IO/Hdf5Writer.h"
#include "Base/ParticleStore.h"
#include "IO/XdmfWriter.h"

namespace dpm {
namespace {

namespace pt = boost::property_tree;

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "dpm_xdmf_" + std::to_string(::getpid()) + "_" + name;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n"), e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Dimensions of an HDF5 dataset, or empty when it does not exist.
std::vector<hsize_t> datasetDims(const std::string& file, const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::vector<hsize_t> dims;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return dims;
  const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (d >= 0) {
    const hid_t s = H5Dget_space(d);
    dims.resize(std::size_t(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, dims.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
  }
  H5Fclose(f);
  return dims;
}

struct Check {
  std::size_t heavyItems = 0;
  std::vector<std::string> problems;
  pt::ptree tree;
};

void walk(const pt::ptree& node, const std::string& folder, Check& c) {
  for (const auto& [tag, child] : node) {
    if (tag == "DataItem" && child.get<std::string>("<xmlattr>.Format", "XML") == "HDF") {
      ++c.heavyItems;
      const std::string ref = trim(child.data());
      const auto colon = ref.find(':');
      const std::string file = folder + "/" + ref.substr(0, colon), path = ref.substr(colon + 1);
      std::vector<hsize_t> stated;
      std::istringstream in(child.get<std::string>("<xmlattr>.Dimensions"));
      for (hsize_t n; in >> n;) stated.push_back(n);
      const std::vector<hsize_t> actual = datasetDims(file, path);
      if (actual.empty()) c.problems.push_back(ref + ": no such dataset");
      else if (actual != stated) c.problems.push_back(ref + ": dimensions differ");
    }
    walk(child, folder, c);
  }
}

// Parses the file (throws if it is not well-formed XML) and checks every HDF5 reference.
Check checkXdmf(const std::string& path) {
  Check c;
  pt::read_xml(path, c.tree);
  walk(c.tree, std::filesystem::path(path).parent_path().string(), c);
  return c;
}

ParticleStore particles(int n) {
  ParticleStore p;
  for (int i = 0; i < n; ++i) p.add(Vec3(i * 1e-4, 0.0, 2e-5), Vec3(0.1 * i, 0, 0), 1e-5 * (1 + i), 4430.0, std::uint32_t(i % 2));
  return p;
}

TEST(XdmfWriter, EveryReferenceExistsWithItsDimensions) {
  const std::string dir = scratch("run");
  std::filesystem::create_directories(dir);
  std::vector<XdmfSnapshot> snapshots;
  {
    Hdf5Writer h5(dir + "/run.h5");
    h5.writeSnapshot(0.0, particles(5));
    snapshots.push_back({"/snapshots/000000", 0.0, 5});
    h5.writeSnapshot(2.5e-3, particles(3));  // particles were deleted
    snapshots.push_back({"/snapshots/000001", 2.5e-3, 3});
    h5.writeArray("/layer/phi_bar", std::vector<double>(4 * 6, 0.3), {4, 6});
    h5.close();
  }
  const XdmfImage image{"phi_bar", "/layer", 6, 4, 1.5e-4, 2.5e-5, 3e-4, 5e-5, {"phi_bar"}};
  writeXdmf(dir + "/run.xdmf", "run.h5", snapshots, {image});
  const Check c = checkXdmf(dir + "/run.xdmf");
  EXPECT_EQ(c.heavyItems, 2u * 6u + 1u);  // position + 5 attributes per snapshot, and the map
  EXPECT_TRUE(c.problems.empty()) << c.problems.front();

  const pt::ptree& domain = c.tree.get_child("Xdmf.Domain");
  EXPECT_EQ(c.tree.get<std::string>("Xdmf.<xmlattr>.Version"), "3.0");
  const pt::ptree& series = domain.get_child("Grid");
  EXPECT_EQ(series.get<std::string>("<xmlattr>.CollectionType"), "Temporal");
  std::vector<double> times;
  std::vector<std::string> counts, attributes;
  for (const auto& [tag, grid] : series) {
    if (tag != "Grid") continue;
    times.push_back(grid.get<double>("Time.<xmlattr>.Value"));
    counts.push_back(grid.get<std::string>("Topology.<xmlattr>.NumberOfElements"));
    EXPECT_EQ(grid.get<std::string>("Topology.<xmlattr>.TopologyType"), "Polyvertex");
    for (const auto& [t, a] : grid)
      if (t == "Attribute") attributes.push_back(a.get<std::string>("<xmlattr>.Name"));
  }
  EXPECT_EQ(times, (std::vector<double>{0.0, 2.5e-3}));
  EXPECT_EQ(counts, (std::vector<std::string>{"5", "3"}));
  EXPECT_EQ(attributes.size(), 10u);
  EXPECT_EQ(attributes[0], "diameter");
  EXPECT_EQ(attributes[1], "velocity");

  // The image: 3DCoRectMesh "1 ny nx", origin and spacing in z y x order.
  for (const auto& [tag, grid] : domain) {
    if (tag != "Grid" || grid.get<std::string>("<xmlattr>.Name") != "phi_bar") continue;
    EXPECT_EQ(grid.get<std::string>("Topology.<xmlattr>.Dimensions"), "1 4 6");
    std::vector<std::string> items;
    for (const auto& [t, item] : grid.get_child("Geometry")) if (t == "DataItem") items.push_back(trim(item.data()));
    ASSERT_EQ(items.size(), 2u);
    std::istringstream origin(items[0]), spacing(items[1]);
    double z0, y0, x0, dz, dy, dx;
    origin >> z0 >> y0 >> x0;
    spacing >> dz >> dy >> dx;
    EXPECT_DOUBLE_EQ(x0, 1.5e-4);
    EXPECT_DOUBLE_EQ(y0, 2.5e-5);
    EXPECT_DOUBLE_EQ(dx, 3e-4);
    EXPECT_DOUBLE_EQ(dy, 5e-5);
  }
  std::filesystem::remove_all(dir);
}

// The check can fail: a field that is not in the file, and wrong dimensions, are reported.
TEST(XdmfWriter, CheckFindsMissingDatasetsAndWrongDimensions) {
  const std::string dir = scratch("bad");
  std::filesystem::create_directories(dir);
  {
    Hdf5Writer h5(dir + "/run.h5");
    h5.writeArray("/layer/phi_bar", std::vector<double>(4 * 6, 0.3), {4, 6});
    h5.close();
  }
  writeXdmf(dir + "/a.xdmf", "run.h5", {{"/snapshots/000000", 0.0, 5}},
            {XdmfImage{"phi_bar", "/layer", 4, 6, 0, 0, 1, 1, {"phi_bar", "missing"}}});  // nx, ny swapped
  const Check c = checkXdmf(dir + "/a.xdmf");
  EXPECT_EQ(c.problems.size(), 6u + 2u);  // the 6 snapshot datasets, "missing", phi_bar's dimensions
  std::filesystem::remove_all(dir);
}

TEST(XdmfWriter, EscapesNamesAndWritesAtomically) {
  const std::string dir = scratch("escape");
  std::filesystem::create_directories(dir);
  writeXdmf(dir + "/b.xdmf", "a&b.h5", {}, {XdmfImage{"map <1>", "/g", 2, 2, 0, 0, 1, 1, {"f\"x"}}});
  pt::ptree tree;
  pt::read_xml(dir + "/b.xdmf", tree);
  const pt::ptree& grid = tree.get_child("Xdmf.Domain.Grid");
  EXPECT_EQ(grid.get<std::string>("<xmlattr>.Name"), "map <1>");
  EXPECT_EQ(grid.get<std::string>("Attribute.<xmlattr>.Name"), "f\"x");
  EXPECT_EQ(trim(grid.get<std::string>("Attribute.DataItem")), "a&b.h5:/g/f\"x");
  EXPECT_FALSE(std::filesystem::exists(dir + "/b.xdmf.tmp"));
  EXPECT_THROW(writeXdmf(dir + "/no/such/folder/c.xdmf", "run.h5", {}, {}), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dpm
