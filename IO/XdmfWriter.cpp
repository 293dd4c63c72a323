#include "IO/XdmfWriter.h"

#include <cstdio>
#include <sstream>

#include "IO/AtomicFile.h"

namespace dpm {

namespace {

std::string escapeXml(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// <DataItem> referring to an HDF5 dataset.
std::string heavyItem(const std::string& h5, const std::string& path, const std::string& dims, const char* type,
                      int precision) {
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"" +
         std::to_string(precision) + "\" Format=\"HDF\">" + escapeXml(h5 + ":" + path) + "</DataItem>";
}

void writeSnapshot(std::ostringstream& x, const std::string& h5, const XdmfSnapshot& s) {
  const std::string n = std::to_string(s.particles);
  const std::string& g = s.group;
  x << "      <Grid Name=\"" << escapeXml(g) << "\" GridType=\"Uniform\">\n"
    << "        <Time Value=\"" << number(s.time) << "\"/>\n"
    << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
    << "        <Geometry GeometryType=\"XYZ\">\n"
    << "          " << heavyItem(h5, g + "/position", n + " 3", "Float", 8) << "\n"
    << "        </Geometry>\n";
  struct Field {
    const char* name;
    const char* kind;
    const char* type;
    int precision;
    bool vector;
  };
  const Field fields[] = {{"diameter", "Scalar", "Float", 8, false},
                          {"velocity", "Vector", "Float", 8, true},
                          {"angular_velocity", "Vector", "Float", 8, true},
                          {"species", "Scalar", "UInt", 4, false},
                          {"id", "Scalar", "UInt", 8, false}};
  for (const Field& f : fields)
    x << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"" << f.kind << "\" Center=\"Node\">\n"
      << "          " << heavyItem(h5, g + "/" + f.name, f.vector ? n + " 3" : n, f.type, f.precision) << "\n"
      << "        </Attribute>\n";
  x << "      </Grid>\n";
}

void writeImage(std::ostringstream& x, const std::string& h5, const XdmfImage& im) {
  const std::string dims = std::to_string(im.ny) + " " + std::to_string(im.nx);
  // XDMF orders structured dimensions, origins and spacings z, y, x; the z spacing is arbitrary
  // (one node in z), dx is used.
  x << "    <Grid Name=\"" << escapeXml(im.name) << "\" GridType=\"Uniform\">\n"
    << "      <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"1 " << dims << "\"/>\n"
    << "      <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
    << "        <DataItem Name=\"Origin\" Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">0 "
    << number(im.y0) << " " << number(im.x0) << "</DataItem>\n"
    << "        <DataItem Name=\"Spacing\" Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
    << number(im.dx) << " " << number(im.dy) << " " << number(im.dx) << "</DataItem>\n"
    << "      </Geometry>\n";
  for (const std::string& f : im.fields)
    x << "      <Attribute Name=\"" << escapeXml(f) << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << "        " << heavyItem(h5, im.group + "/" + f, dims, "Float", 8) << "\n"
      << "      </Attribute>\n";
  x << "    </Grid>\n";
}

}  // namespace

void writeXdmf(const std::string& xdmfPath, const std::string& h5FileName, const std::vector<XdmfSnapshot>& snapshots,
               const std::vector<XdmfImage>& images) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n";
  if (!snapshots.empty()) {
    x << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfSnapshot& s : snapshots) writeSnapshot(x, h5FileName, s);
    x << "    </Grid>\n";
  }
  for (const XdmfImage& im : images) writeImage(x, h5FileName, im);
  x << "  </Domain>\n"
    << "</Xdmf>\n";
  writeFileAtomically(xdmfPath, x.str());
}

}  // namespace dpm
