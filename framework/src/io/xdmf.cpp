#include "hdisim/io/xdmf.hpp"

#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "hdisim/io/atomic_file.hpp"

namespace hdisim::io {

void write_grid_mesh(Hdf5Writer& w, const Grid& g) {
  const std::size_t nx = g.nx(), ny = g.ny();
  std::vector<double> points(2 * nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      points[2 * (j * nx + i)] = g.x_m[i];
      points[2 * (j * nx + i) + 1] = g.y_m[j];
    }
  std::vector<std::int64_t> quads;
  quads.reserve(4 * (nx - 1) * (ny - 1));
  for (std::size_t j = 0; j + 1 < ny; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      const auto n = std::int64_t(j * nx + i);
      quads.insert(quads.end(), {n, n + 1, n + 1 + std::int64_t(nx), n + std::int64_t(nx)});
    }
  w.write("mesh/points_m", points, nx * ny, 2, "m");
  w.write("mesh/quads", quads, (nx - 1) * (ny - 1), 4);
}

namespace {

// One grid: the mesh (shared by every step, read from mesh_file) and the fields.
std::string grid_xml(const Grid& g, const std::string& mesh_file, const XdmfStep& step, bool with_time,
                     const std::string& indent) {
  const std::size_t nx = g.nx(), ny = g.ny(), cells = (nx - 1) * (ny - 1);
  char buf[512];
  std::string x;
  std::snprintf(buf, sizeof buf, "%s<Grid Name=\"t = %.9g s\" GridType=\"Uniform\">\n", indent.c_str(), step.t_s);
  x += buf;
  if (with_time) {
    std::snprintf(buf, sizeof buf, "%s  <Time Value=\"%.17g\"/>\n", indent.c_str(), step.t_s);
    x += buf;
  }
  std::snprintf(buf, sizeof buf,
                "%s  <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"%zu\">\n"
                "%s    <DataItem DataType=\"Int\" Precision=\"8\" Dimensions=\"%zu 4\" Format=\"HDF\">%s:/mesh/quads</DataItem>\n"
                "%s  </Topology>\n"
                "%s  <Geometry GeometryType=\"XY\">\n"
                "%s    <DataItem DataType=\"Float\" Precision=\"8\" Dimensions=\"%zu 2\" Format=\"HDF\">%s:/mesh/points_m</DataItem>\n"
                "%s  </Geometry>\n",
                indent.c_str(), cells, indent.c_str(), cells, mesh_file.c_str(), indent.c_str(), indent.c_str(),
                indent.c_str(), nx * ny, mesh_file.c_str(), indent.c_str());
  x += buf;
  // The dimensions as the file has them: ParaView reads nx * ny node values either way.
  const std::string dims = step.flat ? std::to_string(nx * ny) : std::to_string(ny) + " " + std::to_string(nx);
  for (const auto& f : step.fields) {
    std::snprintf(buf, sizeof buf,
                  "%s  <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n"
                  "%s    <DataItem DataType=\"Float\" Precision=\"8\" Dimensions=\"%s\" Format=\"HDF\">%s:/%s</DataItem>\n"
                  "%s  </Attribute>\n",
                  indent.c_str(), f.c_str(), indent.c_str(), dims.c_str(), step.file.c_str(), f.c_str(),
                  indent.c_str());
    x += buf;
  }
  return x + indent + "</Grid>\n";
}

}  // namespace

void write_xdmf(const std::filesystem::path& xmf, const Grid& g, const std::string& mesh_file,
                const std::vector<XdmfStep>& steps, bool temporal) {
  if (!temporal && steps.size() != 1)
    throw std::logic_error(xmf.string() + ": a single XDMF grid needs one step, got " + std::to_string(steps.size()));
  std::string x = "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  if (temporal) {
    // Every step names the mesh again (the same datasets, read once by ParaView):
    // simpler for readers than an XInclude of a shared grid.
    x += "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& s : steps) x += grid_xml(g, mesh_file, s, true, "      ");
    x += "    </Grid>\n";
  } else {
    x += grid_xml(g, mesh_file, steps.front(), false, "    ");
  }
  x += "  </Domain>\n</Xdmf>\n";
  write_text_atomically(xmf, x);
}

}  // namespace hdisim::io
