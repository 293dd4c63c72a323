#pragma once
// Simulation output in one HDF5 file (C API):
//   /snapshots/NNNNNN/{position, velocity, angular_velocity, radius, diameter, mass, species, id}
//   /series/<name>   extendible rows x columns table (energies over time, ...)
//   attributes on any group, and whole arrays at any path for analysis results.
// Not thread-safe: call it from one thread only.
#include <hdf5.h>

#include <cstddef>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace dpm {

class ParticleStore;

class Hdf5Writer {
 public:
  // Creates (truncates) the file. Throws std::runtime_error naming the path on failure.
  explicit Hdf5Writer(const std::string& path);
  // Opens an existing file to go on writing a resumed run: snapshots and series rows later than
  // `time` are dropped (they were written after the restart point) and numbering goes on.
  Hdf5Writer(const std::string& path, double time);
  ~Hdf5Writer();  // closes the file if still open; never throws
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  // Scalar attribute on `group` ("/", "/parameters", ...); missing groups are created and an
  // existing attribute of that name is replaced. Strings are variable-length UTF-8.
  void setAttribute(const std::string& group, const std::string& name, double value);
  void setAttribute(const std::string& group, const std::string& name, long long value);
  // A boolean as the usual HDF5 enum (8-bit, FALSE = 0, TRUE = 1), which h5py reads as numpy.bool_.
  void setAttribute(const std::string& group, const std::string& name, bool value);
  void setAttribute(const std::string& group, const std::string& name, const std::string& value);
  void setAttribute(const std::string& group, const std::string& name, const char* value) {
    setAttribute(group, name, std::string(value));
  }
  // Any other integer (int, std::size_t, ...) is stored as a 64-bit signed integer.
  template <class Integer, std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>, int> = 0>
  void setAttribute(const std::string& group, const std::string& name, Integer value) {
    setAttribute(group, name, static_cast<long long>(value));
  }

  // Writes /snapshots/NNNNNN (running index from 0) with attributes `time` and `particles`.
  void writeSnapshot(double time, const ParticleStore& particles);
  std::size_t snapshotCount() const { return snapshotCount_; }

  // Appends one row to /series/<name>, created on the first call with a `columns` attribute
  // (names joined by commas). Throws if the columns differ from the first call or from row.size().
  void appendSeries(const std::string& name, const std::vector<std::string>& columns,
                    const std::vector<double>& row);

  // Writes a whole double dataset of shape `dims` (empty dims: scalar), creating parent groups
  // and replacing an existing dataset at `path`.
  void writeArray(const std::string& path, const std::vector<double>& values, const std::vector<hsize_t>& dims);

  void flush();
  // Closes the file; throws if HDF5 objects are still open or closing fails. Safe to call twice.
  void close();
  bool isOpen() const { return file_ >= 0; }
  const std::string& path() const { return path_; }

 private:
  hid_t requireFile() const;
  hid_t openOrCreateGroup(const std::string& group);  // caller closes the returned id
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  hid_t file_ = -1;
  std::size_t snapshotCount_ = 0;
  std::map<std::string, std::string> seriesColumns_;  // series name -> joined column names
};

}  // namespace dpm
