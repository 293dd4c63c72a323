#pragma once
// An XDMF 3 file beside run.h5, so that ParaView (File > Open, "XDMF Reader") shows the particle
// snapshots over time as points and analysis maps as images. It holds only XML; the data stay in
// the HDF5 file, referenced as "<h5FileName>:<dataset path>" (relative to the XDMF file's folder).
#include <cstddef>
#include <string>
#include <vector>

namespace dpm {

// One /snapshots/NNNNNN group as written by Hdf5Writer::writeSnapshot.
struct XdmfSnapshot {
  std::string group;  // "/snapshots/000000"
  double time;
  std::size_t particles;
};

// A regular 2D map of node values: dataset <group>/<field> of shape (ny, nx), point (i, j) at
// (x0 + i dx, y0 + j dy, 0).
struct XdmfImage {
  std::string name, group;
  std::size_t nx, ny;
  double x0, y0, dx, dy;
  std::vector<std::string> fields;
};

// Writes (atomically) a temporal collection "particles" of the snapshots (Polyvertex points with the
// attributes diameter, velocity, angular_velocity, species, id) and each image as a 3DCoRectMesh one
// node thick in z. (ParaView's Xdmf3 reader places a 2DCoRectMesh in its y-z plane, hence 3D.)
// Throws std::runtime_error naming the path on failure.
void writeXdmf(const std::string& xdmfPath, const std::string& h5FileName, const std::vector<XdmfSnapshot>& snapshots,
               const std::vector<XdmfImage>& images);

}  // namespace dpm
