#include "IO/SnapshotReader.h"

#include <hdf5.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace dpm {

namespace {
struct Closer {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Closer() {
    if (id >= 0) close(id);
  }
};

std::vector<double> readDoubles(hid_t group, const char* name, std::size_t expected, const std::string& path) {
  Closer set{H5Dopen2(group, name, H5P_DEFAULT), H5Dclose};
  std::vector<double> v(expected);
  if (set.id < 0 || H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw std::runtime_error("'" + path + "': cannot read dataset " + name);
  return v;
}
}  // namespace

double readSnapshot(const std::string& path, int index, double density, std::uint32_t species, ParticleStore& p) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Closer file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw std::runtime_error("cannot open '" + path + "' as an HDF5 file");
  Closer snapshots{H5Gopen2(file.id, "/snapshots", H5P_DEFAULT), H5Gclose};
  H5G_info_t info;
  if (snapshots.id < 0 || H5Gget_info(snapshots.id, &info) < 0 || info.nlinks == 0)
    throw std::runtime_error("'" + path + "' has no snapshots");
  const long chosen = index < 0 ? long(info.nlinks) - 1 : index;
  char name[32];
  std::snprintf(name, sizeof name, "%06ld", chosen);
  Closer group{H5Gopen2(snapshots.id, name, H5P_DEFAULT), H5Gclose};
  if (group.id < 0) throw std::runtime_error("'" + path + "' has no snapshot " + name);
  long long count = 0;
  double time = 0.0;
  {
    Closer a{H5Aopen(group.id, "particles", H5P_DEFAULT), H5Aclose};
    Closer t{H5Aopen(group.id, "time", H5P_DEFAULT), H5Aclose};
    if (a.id < 0 || t.id < 0 || H5Aread(a.id, H5T_NATIVE_LLONG, &count) < 0 ||
        H5Aread(t.id, H5T_NATIVE_DOUBLE, &time) < 0)
      throw std::runtime_error("'" + path + "': snapshot " + name + " lacks its attributes");
  }
  const std::size_t n = std::size_t(count);
  const std::vector<double> x = readDoubles(group.id, "position", 3 * n, path);
  const std::vector<double> v = readDoubles(group.id, "velocity", 3 * n, path);
  const std::vector<double> w = readDoubles(group.id, "angular_velocity", 3 * n, path);
  const std::vector<double> r = readDoubles(group.id, "radius", n, path);
  for (std::size_t i = 0; i < n; ++i)
    p.add(Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]), Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]), r[i], density,
          species, Vec3(w[3 * i], w[3 * i + 1], w[3 * i + 2]));
  return time;
}

}  // namespace dpm
