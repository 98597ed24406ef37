// The XDMF index of io/frames_index.hpp: hyperslabs into frames.h5's extendible datasets, one grid per frame
// and collection; a frame without contacts has an empty contacts grid.
#include "io/frames_index.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/write_error.hpp"

namespace tpd::io {

namespace {

// An XDMF hyperslab of an HDF5 dataset of dimensions `full`: `count` rows from row `first` along axis 0,
// all of the other axes. A per-frame set (axis 0 the frames, count 1) reads as one frame, without that axis.
enum class Axis { frames, rows };
void hyperslab(std::ostream& x, const std::string& file, const std::string& set, const char* number_type,
               std::vector<std::uint64_t> full, std::uint64_t first, std::uint64_t count, Axis axis) {
  const std::size_t rank = full.size();
  std::vector<std::uint64_t> start(rank, 0), stride(rank, 1), size = full;
  start[0] = first;
  size[0] = count;
  auto row = [&](const std::vector<std::uint64_t>& v, std::size_t from) {
    std::ostringstream o;
    for (std::size_t a = from; a < v.size(); ++a) o << (a > from ? " " : "") << v[a];
    return o.str();
  };
  const std::string dims = axis == Axis::frames ? row(size, 1) : row(size, 0);
  x << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << dims << "\">\n"
    << "<DataItem Dimensions=\"3 " << rank << "\" Format=\"XML\">" << row(start, 0) << ' ' << row(stride, 0) << ' '
    << row(size, 0) << "</DataItem>\n"
    << "<DataItem Dimensions=\"" << row(full, 0) << "\" NumberType=\"" << number_type
    << "\" Precision=\"8\" Format=\"HDF\">" << file << ":/" << set << "</DataItem>\n</DataItem>\n";
}

}  // namespace

void write_frames_index(const std::string& xmf_path, const FramesIndex& index) {
  const std::string tmp = xmf_path + ".tmp";
  {
    std::ofstream x(tmp);
    x.precision(17);
    const std::uint64_t f = index.times.size(), n = index.grains, m = index.contact_offsets.back();
    // Two temporal collections: the grains as points, and the contacts as lines (a frame without contacts
    // has an empty grid, so that a reader never shows an earlier frame's lines). Each is one block of
    // the same name in ParaView, whatever the frame.
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
      << "<Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    // A grain attribute reads frame k of a per-frame set; a contact attribute reads rows of a contact set.
    auto attribute = [&](const char* name, const char* type, const std::string& set,
                         const std::vector<std::uint64_t>& full, std::uint64_t first, std::uint64_t count, Axis axis) {
      x << "<Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\""
        << (axis == Axis::frames ? "Node" : "Cell") << "\">\n";
      hyperslab(x, index.h5_name, set, "Float", full, first, count, axis);
      x << "</Attribute>\n";
    };
    for (std::uint64_t k = 0; k < f; ++k) {
      x << "<Grid Name=\"grains\" GridType=\"Uniform\">\n<Time Value=\"" << index.times[k] << "\"/>\n"
        << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
        << "<Geometry GeometryType=\"XYZ\">\n";
      hyperslab(x, index.h5_name, "position", "Float", {f, n, 3}, k, 1, Axis::frames);
      x << "</Geometry>\n";
      attribute("radius", "Scalar", "radius", {f, n}, k, 1, Axis::frames);
      attribute("velocity", "Vector", "velocity", {f, n, 3}, k, 1, Axis::frames);
      if (index.with_temperature) attribute("temperature", "Scalar", "temperature", {f, n}, k, 1, Axis::frames);
      if (index.lines) {
        x << "<Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n<DataItem Dimensions=\"" << n
          << "\" NumberType=\"UInt\" Precision=\"8\" Format=\"HDF\">" << index.h5_name << ":/id</DataItem>\n</Attribute>\n";
      }
      x << "</Grid>\n";
    }
    x << "</Grid>\n";
    if (index.lines) {
      x << "<Grid Name=\"contacts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (std::uint64_t k = 0; k < f; ++k) {
        const std::uint64_t c0 = index.contact_offsets[k], lines = index.contact_offsets[k + 1] - c0;
        x << "<Grid Name=\"contacts\" GridType=\"Uniform\">\n<Time Value=\"" << index.times[k] << "\"/>\n";
        if (lines == 0) {  // no lines; one point at the origin, since readers refuse a geometry of none
          x << "<Topology TopologyType=\"Polyline\" NumberOfElements=\"0\" NodesPerElement=\"2\"/>\n"
            << "<Geometry GeometryType=\"XYZ\">\n<DataItem Dimensions=\"1 3\" Format=\"XML\">0 0 0</DataItem>\n</Geometry>\n</Grid>\n";
          continue;
        }
        x << "<Topology TopologyType=\"Polyline\" NumberOfElements=\"" << lines << "\" NodesPerElement=\"2\">\n";
        hyperslab(x, index.h5_name, "contacts/line_index", "Int", {index.line_index_rows, 2}, 0, lines, Axis::rows);
        x << "</Topology>\n<Geometry GeometryType=\"XYZ\">\n";
        hyperslab(x, index.h5_name, "contacts/line_point", "Float", {2 * m, 3}, 2 * c0, 2 * lines, Axis::rows);
        x << "</Geometry>\n";
        attribute("normal_force", "Scalar", "contacts/normal_force", {m}, c0, lines, Axis::rows);
        attribute("tangential_force", "Scalar", "contacts/tangential_force", {m}, c0, lines, Axis::rows);
        if (index.with_temperature) {
          attribute("conductance", "Scalar", "contacts/conductance", {m}, c0, lines, Axis::rows);
          attribute("heat_flow", "Scalar", "contacts/heat_flow", {m}, c0, lines, Axis::rows);
        }
        x << "</Grid>\n";
      }
      x << "</Grid>\n";
    }
    x << "</Domain>\n</Xdmf>\n";
    x.flush();
    if (!x) {
      x.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw WriteError("cannot write " + xmf_path + " (is the disk full?)");
    }
  }
  std::filesystem::rename(tmp, xmf_path);
}

}  // namespace tpd::io
