#include "IO/Hdf5Writer.h"

#include <cmath>

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "Base/ParticleStore.h"

namespace dpm {

namespace {

// A file whose close failed (a full disk) stays half-open inside the HDF5 library, and the
// library's own clean-up at exit then crashes on it. Every file here is closed explicitly, so that
// clean-up is not needed: it is switched off before the library's first use (static start-up).
const bool noHdf5CleanupAtExit = (H5dont_atexit(), true);

}  // namespace

namespace {

// Owns one HDF5 id and releases it with the matching close function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

// First and innermost description on the HDF5 error stack (read before any further API call).
std::string hdf5ErrorDetail() {
  std::vector<std::string> descriptions;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* error, void* data) -> herr_t {
        if (error->desc != nullptr) static_cast<std::vector<std::string>*>(data)->push_back(error->desc);
        return 0;
      },
      &descriptions);
  if (descriptions.empty()) return "";
  std::string detail = " (" + descriptions.front();
  if (descriptions.size() > 1) detail += ": " + descriptions.back();
  return detail + ")";
}

[[noreturn]] void throwHdf5(const std::string& filePath, const std::string& what) {
  const std::string detail = hdf5ErrorDetail();
  throw std::runtime_error("Hdf5Writer '" + filePath + "': " + what + detail);
}

// "a//b/" -> "/a/b"; "" and "/" -> "/".
std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : path + "/") {
    if (c != '/') {
      part += c;
    } else if (!part.empty()) {
      parts.push_back(part);
      part.clear();
    }
  }
  return parts;
}

std::string joinPath(const std::vector<std::string>& parts, std::size_t count) {
  std::string path;
  for (std::size_t k = 0; k < count; ++k) path += "/" + parts[k];
  return path.empty() ? "/" : path;
}

std::string joinColumns(const std::vector<std::string>& columns) {
  std::string joined;
  for (std::size_t k = 0; k < columns.size(); ++k) joined += (k > 0 ? "," : "") + columns[k];
  return joined;
}

std::size_t splitColumnCount(const std::string& joined) {
  std::size_t count = 1;
  for (const char c : joined) count += c == ',' ? 1 : 0;
  return count;
}

}  // namespace

Hdf5Writer::Hdf5Writer(const std::string& path) : path_(path) {
  // Failures become exceptions; HDF5's own stderr dump would only duplicate them.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throwHdf5(path_, "cannot create file");
}

namespace {
std::string readStringAttribute(const std::string& file, hid_t location, const char* name) {
  Handle attribute(H5Aopen(location, name, H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(attribute.get()), H5Tclose);
  if (attribute.get() < 0 || type.get() < 0) throwHdf5(file, std::string("cannot read attribute '") + name + "'");
  Handle memoryType(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memoryType.get(), H5T_VARIABLE);
  H5Tset_cset(memoryType.get(), H5T_CSET_UTF8);
  char* text = nullptr;
  if (H5Aread(attribute.get(), memoryType.get(), &text) < 0) throwHdf5(file, std::string("cannot read '") + name + "'");
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

double readDoubleAttribute(const std::string& file, hid_t location, const char* name) {
  Handle attribute(H5Aopen(location, name, H5P_DEFAULT), H5Aclose);
  double value = 0.0;
  if (attribute.get() < 0 || H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    throwHdf5(file, std::string("cannot read attribute '") + name + "'");
  return value;
}

herr_t collectName(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}
}  // namespace

Hdf5Writer::Hdf5Writer(const std::string& path, double time) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) throwHdf5(path_, "cannot open file to resume");
  // snapshots are numbered in time order: keep those up to `time`
  for (;;) {
    char name[32];
    std::snprintf(name, sizeof name, "/snapshots/%06zu", snapshotCount_);
    if (H5Lexists(file_, "/snapshots", H5P_DEFAULT) <= 0 || H5Lexists(file_, name, H5P_DEFAULT) <= 0) break;
    Handle group(H5Gopen2(file_, name, H5P_DEFAULT), H5Gclose);
    if (readDoubleAttribute(path_, group.get(), "time") > time) {
      for (std::size_t k = snapshotCount_;; ++k) {
        std::snprintf(name, sizeof name, "/snapshots/%06zu", k);
        if (H5Lexists(file_, name, H5P_DEFAULT) <= 0) break;
        if (H5Ldelete(file_, name, H5P_DEFAULT) < 0) fail(std::string("cannot drop ") + name);
      }
      break;
    }
    ++snapshotCount_;
  }
  // series: keep the rows whose first column (time) is up to `time`
  if (H5Lexists(file_, "/series", H5P_DEFAULT) <= 0) return;
  Handle series(H5Gopen2(file_, "/series", H5P_DEFAULT), H5Gclose);
  std::vector<std::string> names;
  H5Literate(series.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collectName, &names);
  for (const std::string& name : names) {
    Handle dataset(H5Dopen2(series.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    Handle space(H5Dget_space(dataset.get()), H5Sclose);
    hsize_t dims[2] = {0, 0};
    if (dataset.get() < 0 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) != 2)
      fail("cannot read series '" + name + "'");
    seriesColumns_["/series/" + name] = readStringAttribute(path_, dataset.get(), "columns");
    std::vector<double> table(dims[0] * dims[1]);
    if (!table.empty() && H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, table.data()) < 0)
      fail("cannot read series '" + name + "'");
    hsize_t keep = 0;
    while (keep < dims[0] && table[keep * dims[1]] <= time) ++keep;
    const hsize_t shrunk[2] = {keep, dims[1]};
    if (H5Dset_extent(dataset.get(), shrunk) < 0) fail("cannot shorten series '" + name + "'");
  }
}

Hdf5Writer::~Hdf5Writer() {
  try {
    close();
  } catch (...) {
    // Destructors must not throw; call close() explicitly to see errors.
  }
}

void Hdf5Writer::fail(const std::string& what) const { throwHdf5(path_, what); }

hid_t Hdf5Writer::requireFile() const {
  if (file_ < 0) throw std::runtime_error("Hdf5Writer '" + path_ + "': file is closed");
  return file_;
}

hid_t Hdf5Writer::openOrCreateGroup(const std::string& group) {
  const std::vector<std::string> parts = splitPath(group);
  hid_t current = H5Gopen2(requireFile(), "/", H5P_DEFAULT);
  if (current < 0) fail("cannot open root group");
  for (std::size_t k = 0; k < parts.size(); ++k) {
    Handle parent(current, H5Gclose);
    const htri_t exists = H5Lexists(parent.get(), parts[k].c_str(), H5P_DEFAULT);
    if (exists < 0) fail("cannot look up '" + joinPath(parts, k + 1) + "'");
    current = exists > 0 ? H5Gopen2(parent.get(), parts[k].c_str(), H5P_DEFAULT)
                         : H5Gcreate2(parent.get(), parts[k].c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (current < 0) fail("cannot open or create group '" + joinPath(parts, k + 1) + "' (is it a dataset?)");
  }
  return current;
}

namespace {

// Scalar attribute, replacing an existing one of the same name.
void writeScalarAttribute(const std::string& filePath, hid_t location, const std::string& name, hid_t fileType,
                          hid_t memoryType, const void* value) {
  const htri_t exists = H5Aexists(location, name.c_str());
  if (exists < 0) throwHdf5(filePath, "cannot look up attribute '" + name + "'");
  if (exists > 0 && H5Adelete(location, name.c_str()) < 0)
    throwHdf5(filePath, "cannot replace attribute '" + name + "'");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (space.get() < 0) throwHdf5(filePath, "cannot create dataspace for attribute '" + name + "'");
  Handle attribute(H5Acreate2(location, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   H5Aclose);
  if (attribute.get() < 0) throwHdf5(filePath, "cannot create attribute '" + name + "'");
  if (H5Awrite(attribute.get(), memoryType, value) < 0) throwHdf5(filePath, "cannot write attribute '" + name + "'");
}

void writeStringAttribute(const std::string& filePath, hid_t location, const std::string& name,
                          const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (type.get() < 0 || H5Tset_size(type.get(), H5T_VARIABLE) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    throwHdf5(filePath, "cannot create string type for attribute '" + name + "'");
  const char* text = value.c_str();
  writeScalarAttribute(filePath, location, name, type.get(), type.get(), &text);
}

// Contiguous dataset of shape `dims` (rank 0: scalar); zero-size shapes are allowed.
void writeDataset(const std::string& filePath, hid_t location, const std::string& name, hid_t fileType,
                  hid_t memoryType, const std::vector<hsize_t>& dims, const void* data) {
  const int rank = static_cast<int>(dims.size());
  Handle space(rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims.data(), dims.data()), H5Sclose);
  if (space.get() < 0) throwHdf5(filePath, "cannot create dataspace for '" + name + "'");
  Handle dataset(H5Dcreate2(location, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose);
  if (dataset.get() < 0) throwHdf5(filePath, "cannot create dataset '" + name + "'");
  if (H5Sget_simple_extent_npoints(space.get()) > 0 &&
      H5Dwrite(dataset.get(), memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throwHdf5(filePath, "cannot write dataset '" + name + "'");
}

std::vector<double> flatten(const std::vector<Vec3>& vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  return flat;
}

}  // namespace

void Hdf5Writer::setAttribute(const std::string& group, const std::string& name, double value) {
  if (!std::isfinite(value)) {  // no NaN or inf in the file: the value is absent, and a flag says so
    setAttribute(group, name + "_defined", false);
    return;
  }
  Handle location(openOrCreateGroup(group), H5Gclose);
  writeScalarAttribute(path_, location.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5Writer::setAttribute(const std::string& group, const std::string& name, long long value) {
  Handle location(openOrCreateGroup(group), H5Gclose);
  writeScalarAttribute(path_, location.get(), name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &value);
}

void Hdf5Writer::setAttribute(const std::string& group, const std::string& name, bool value) {
  Handle location(openOrCreateGroup(group), H5Gclose);
  Handle type(H5Tenum_create(H5T_NATIVE_SCHAR), H5Tclose);
  const signed char no = 0, yes = 1, flag = value ? yes : no;
  if (type.get() < 0 || H5Tenum_insert(type.get(), "FALSE", &no) < 0 || H5Tenum_insert(type.get(), "TRUE", &yes) < 0)
    throwHdf5(path_, "cannot create the boolean type for attribute '" + name + "'");
  writeScalarAttribute(path_, location.get(), name, type.get(), type.get(), &flag);
}

void Hdf5Writer::setAttribute(const std::string& group, const std::string& name, const std::string& value) {
  Handle location(openOrCreateGroup(group), H5Gclose);
  writeStringAttribute(path_, location.get(), name, value);
}

void Hdf5Writer::writeSnapshot(double time, const ParticleStore& particles) {
  const std::size_t n = particles.size();
  if (particles.velocity.size() != n || particles.angularVelocity.size() != n || particles.radius.size() != n ||
      particles.mass.size() != n || particles.species.size() != n || particles.id.size() != n)
    throw std::runtime_error("Hdf5Writer '" + path_ + "': particle arrays have inconsistent sizes");

  char name[32];
  std::snprintf(name, sizeof name, "/snapshots/%06zu", snapshotCount_);
  Handle group(openOrCreateGroup(name), H5Gclose);
  const hid_t g = group.get();
  const std::vector<hsize_t> vectorDims{n, 3};
  const std::vector<hsize_t> scalarDims{n};

  writeDataset(path_, g, "position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, vectorDims, flatten(particles.position).data());
  writeDataset(path_, g, "velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, vectorDims, flatten(particles.velocity).data());
  writeDataset(path_, g, "angular_velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, vectorDims,
               flatten(particles.angularVelocity).data());
  writeDataset(path_, g, "radius", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalarDims, particles.radius.data());
  std::vector<double> diameter(particles.radius);
  for (double& d : diameter) d *= 2.0;
  writeDataset(path_, g, "diameter", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalarDims, diameter.data());
  writeDataset(path_, g, "mass", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalarDims, particles.mass.data());
  writeDataset(path_, g, "species", H5T_STD_U32LE, H5T_NATIVE_UINT32, scalarDims, particles.species.data());
  writeDataset(path_, g, "id", H5T_STD_U64LE, H5T_NATIVE_UINT64, scalarDims, particles.id.data());

  writeScalarAttribute(path_, g, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time);
  const long long count = static_cast<long long>(n);
  writeScalarAttribute(path_, g, "particles", H5T_STD_I64LE, H5T_NATIVE_LLONG, &count);
  ++snapshotCount_;
}

void Hdf5Writer::appendSeries(const std::string& name, const std::vector<std::string>& columns,
                              const std::vector<double>& row) {
  const std::vector<std::string> parts = splitPath("/series/" + name);
  const std::string datasetPath = joinPath(parts, parts.size());
  if (parts.size() < 2) throw std::runtime_error("Hdf5Writer '" + path_ + "': empty series name");
  if (row.empty() || columns.size() != row.size())
    throw std::runtime_error("Hdf5Writer '" + path_ + "': series '" + name + "' has " +
                             std::to_string(columns.size()) + " column names but " + std::to_string(row.size()) +
                             " values");
  const hsize_t columnCount = row.size();
  const std::string joined = joinColumns(columns);

  Handle parent(openOrCreateGroup(joinPath(parts, parts.size() - 1)), H5Gclose);
  const char* leaf = parts.back().c_str();
  const auto known = seriesColumns_.find(datasetPath);
  if (known == seriesColumns_.end()) {
    // First row: chunked table with unlimited rows.
    const hsize_t dims[2] = {0, columnCount};
    const hsize_t maxDims[2] = {H5S_UNLIMITED, columnCount};
    const hsize_t chunk[2] = {columnCount < 256 ? 4096 / columnCount : 16, columnCount};
    Handle space(H5Screate_simple(2, dims, maxDims), H5Sclose);
    Handle properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (space.get() < 0 || properties.get() < 0 || H5Pset_chunk(properties.get(), 2, chunk) < 0)
      fail("cannot set up series '" + datasetPath + "'");
    Handle dataset(H5Dcreate2(parent.get(), leaf, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, properties.get(),
                              H5P_DEFAULT),
                   H5Dclose);
    if (dataset.get() < 0) fail("cannot create series '" + datasetPath + "'");
    writeStringAttribute(path_, dataset.get(), "columns", joined);
    seriesColumns_[datasetPath] = joined;
  } else if (known->second != joined) {
    const std::size_t knownCount = splitColumnCount(known->second);
    if (knownCount != columnCount)
      throw std::runtime_error("Hdf5Writer '" + path_ + "': series '" + name + "' has " + std::to_string(knownCount) +
                               " columns, got " + std::to_string(columnCount));
    throw std::runtime_error("Hdf5Writer '" + path_ + "': series '" + name + "' was created with columns '" +
                             known->second + "', not '" + joined + "'");
  }

  Handle dataset(H5Dopen2(parent.get(), leaf, H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0) fail("cannot open series '" + datasetPath + "'");
  hsize_t dims[2] = {0, 0};
  {
    Handle space(H5Dget_space(dataset.get()), H5Sclose);
    if (space.get() < 0 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) != 2)
      fail("cannot read the shape of series '" + datasetPath + "'");
  }
  const hsize_t newDims[2] = {dims[0] + 1, columnCount};
  if (H5Dset_extent(dataset.get(), newDims) < 0) fail("cannot extend series '" + datasetPath + "'");
  Handle fileSpace(H5Dget_space(dataset.get()), H5Sclose);
  const hsize_t start[2] = {dims[0], 0};
  const hsize_t count[2] = {1, columnCount};
  Handle memorySpace(H5Screate_simple(2, count, nullptr), H5Sclose);
  if (fileSpace.get() < 0 || memorySpace.get() < 0 ||
      H5Sselect_hyperslab(fileSpace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
      H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, memorySpace.get(), fileSpace.get(), H5P_DEFAULT, row.data()) < 0)
    fail("cannot append to series '" + datasetPath + "'");
}

void Hdf5Writer::writeArray(const std::string& path, const std::vector<double>& values,
                            const std::vector<hsize_t>& dims) {
  const std::vector<std::string> parts = splitPath(path);
  if (parts.empty()) throw std::runtime_error("Hdf5Writer '" + path_ + "': empty dataset path");
  const std::string datasetPath = joinPath(parts, parts.size());
  hsize_t expected = 1;
  for (const hsize_t d : dims) expected *= d;
  if (expected != values.size())
    throw std::runtime_error("Hdf5Writer '" + path_ + "': '" + datasetPath + "' has " +
                             std::to_string(values.size()) + " values, its shape needs " + std::to_string(expected));
  for (const double v : values)
    if (!std::isfinite(v))
      throw std::logic_error("Hdf5Writer '" + path_ + "': '" + datasetPath +
                             "' holds a non-finite value (write it as absent, with a count or a flag)");

  Handle parent(openOrCreateGroup(joinPath(parts, parts.size() - 1)), H5Gclose);
  const char* leaf = parts.back().c_str();
  const htri_t exists = H5Lexists(parent.get(), leaf, H5P_DEFAULT);
  if (exists < 0) fail("cannot look up '" + datasetPath + "'");
  if (exists > 0) {
    {
      Handle old(H5Dopen2(parent.get(), leaf, H5P_DEFAULT), H5Dclose);
      if (old.get() < 0) fail("'" + datasetPath + "' exists and is not a dataset");
    }
    if (H5Ldelete(parent.get(), leaf, H5P_DEFAULT) < 0) fail("cannot replace '" + datasetPath + "'");
    seriesColumns_.erase(datasetPath);
  }
  writeDataset(path_, parent.get(), leaf, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, values.data());
}

void Hdf5Writer::flush() {
  if (H5Fflush(requireFile(), H5F_SCOPE_GLOBAL) < 0) fail("cannot flush");
}

void Hdf5Writer::close() {
  if (file_ < 0) return;
  const ssize_t openObjects = H5Fget_obj_count(file_, H5F_OBJ_ALL);  // the file itself counts as one
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  if (status < 0) throwHdf5(path_, "cannot close file");
  if (openObjects != 1)
    throw std::runtime_error("Hdf5Writer '" + path_ + "': " + std::to_string(openObjects - 1) +
                             " HDF5 objects were still open at close");
}

}  // namespace dpm
