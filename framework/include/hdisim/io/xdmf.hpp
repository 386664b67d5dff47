// XDMF 3 descriptions (.xmf) of fields stored in HDF5 files, which ParaView opens
// (and meshio reads): the slider's grid as quadrilaterals with the nodes' x and y in
// m, every field as node data (docs/file-formats.md, "XDMF").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "hdisim/core/grid.hpp"
#include "hdisim/io/hdf5_file.hpp"

namespace hdisim::io {

// The grid into `w`: mesh/points_m (nodes x 2: x, y; node j * nx + i, as the fields'
// row-major ny x nx order) and mesh/quads (cells x 4 node indices, counter-clockwise).
void write_grid_mesh(Hdf5Writer& w, const Grid& g);

struct XdmfStep {
  double t_s = 0;
  std::string file;                 // the HDF5 file of the fields, relative to the .xmf
  std::vector<std::string> fields;  // its datasets, named with their units
  // The fields' shape in the file: nx * ny values in node order (what meshio.read
  // accepts), or ny x nx (a run's snapshots, as h5py users index them).
  bool flat = false;
};

// `mesh_file` (relative to the .xmf) holds write_grid_mesh's datasets. temporal: a
// temporal collection of the steps (a run's snapshots); else one grid (steps.size()
// must be 1: steady, pressure). Replaces the file atomically.
void write_xdmf(const std::filesystem::path& xmf, const Grid& g, const std::string& mesh_file,
                const std::vector<XdmfStep>& steps, bool temporal);

}  // namespace hdisim::io
