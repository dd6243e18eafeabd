#include "core/mesh/vtk_export.h"

#include <limits>
#include <sstream>

#include "core/base/atomic_file.h"

namespace deformplan {
namespace {

constexpr int kVtkTetra = 10;  // VTK's cell type id for a linear tetrahedron.

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Status CheckFields(const std::string& path, const std::vector<VtkField>& fields, const char* kind,
                   int columns) {
  for (const VtkField& f : fields) {
    const std::string what = path + ": " + kind + " field '" + f.name + "'";
    if (f.name.empty() || f.name.find_first_of(" \t\n\"'<>&") != std::string::npos) {
      return Status::Error(what +
                           ": the name must be non-empty without whitespace, quotes, "
                           "'<', '>' or '&'");
    }
    if (f.values.rows() != 1 && f.values.rows() != 3) {
      return Status::Error(what + ": needs 1 or 3 components, got " +
                           std::to_string(f.values.rows()));
    }
    if (f.values.cols() != columns) {
      return Status::Error(what + ": needs " + std::to_string(columns) + " columns, got " +
                           std::to_string(f.values.cols()));
    }
  }
  return Status::Ok();
}

// Writes the columns of `values`, one per line.
void WriteColumns(const Eigen::MatrixXd& values, std::ostream* out) {
  for (Eigen::Index c = 0; c < values.cols(); ++c) {
    for (Eigen::Index r = 0; r < values.rows(); ++r) *out << (r ? " " : "") << values(r, c);
    *out << "\n";
  }
}

void WriteLegacyFields(const std::vector<VtkField>& fields, std::ostream* out) {
  for (const VtkField& f : fields) {
    if (f.values.rows() == 1) {
      *out << "SCALARS " << f.name << " double 1\nLOOKUP_TABLE default\n";
    } else {
      *out << "VECTORS " << f.name << " double\n";
    }
    WriteColumns(f.values, out);
  }
}

std::string Legacy(const TetMesh& mesh, const std::vector<VtkField>& point_data,
                   const std::vector<VtkField>& cell_data) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  const int nv = mesh.num_vertices(), ne = mesh.num_tets();
  out << "# vtk DataFile Version 3.0\ndeformplan tet mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      << "POINTS " << nv << " double\n";
  WriteColumns(mesh.rest, &out);
  out << "CELLS " << ne << " " << 5 * ne << "\n";
  for (int t = 0; t < ne; ++t) {
    out << 4;
    for (int k = 0; k < 4; ++k) out << " " << mesh.tets(k, t);
    out << "\n";
  }
  out << "CELL_TYPES " << ne << "\n";
  for (int t = 0; t < ne; ++t) out << kVtkTetra << "\n";
  if (!point_data.empty()) {
    out << "POINT_DATA " << nv << "\n";
    WriteLegacyFields(point_data, &out);
  }
  if (!cell_data.empty()) {
    out << "CELL_DATA " << ne << "\n";
    WriteLegacyFields(cell_data, &out);
  }
  return out.str();
}

void WriteXmlArray(const std::string& type, const std::string& name, int components,
                   const std::ostringstream& body, std::ostream* out) {
  *out << "<DataArray type=\"" << type << "\"";
  if (!name.empty()) *out << " Name=\"" << name << "\"";
  *out << " NumberOfComponents=\"" << components << "\" format=\"ascii\">\n"
       << body.str() << "</DataArray>\n";
}

void WriteXmlFields(const char* tag, const std::vector<VtkField>& fields, std::ostream* out) {
  *out << "<" << tag << ">\n";
  for (const VtkField& f : fields) {
    std::ostringstream body;
    body.precision(std::numeric_limits<double>::max_digits10);
    WriteColumns(f.values, &body);
    WriteXmlArray("Float64", f.name, static_cast<int>(f.values.rows()), body, out);
  }
  *out << "</" << tag << ">\n";
}

std::string Xml(const TetMesh& mesh, const std::vector<VtkField>& point_data,
                const std::vector<VtkField>& cell_data) {
  const int nv = mesh.num_vertices(), ne = mesh.num_tets();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << nv << "\" NumberOfCells=\"" << ne
      << "\">\n";
  WriteXmlFields("PointData", point_data, &out);
  WriteXmlFields("CellData", cell_data, &out);

  std::ostringstream points, connectivity, offsets, types;
  points.precision(std::numeric_limits<double>::max_digits10);
  WriteColumns(mesh.rest, &points);
  for (int t = 0; t < ne; ++t) {
    for (int k = 0; k < 4; ++k) connectivity << (k ? " " : "") << mesh.tets(k, t);
    connectivity << "\n";
    offsets << 4 * (t + 1) << "\n";
    types << kVtkTetra << "\n";
  }
  out << "<Points>\n";
  WriteXmlArray("Float64", "", 3, points, &out);
  out << "</Points>\n<Cells>\n";
  WriteXmlArray("Int64", "connectivity", 1, connectivity, &out);
  WriteXmlArray("Int64", "offsets", 1, offsets, &out);
  WriteXmlArray("UInt8", "types", 1, types, &out);
  out << "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out.str();
}

}  // namespace

StatusOr<std::string> VtkText(const std::string& path, const TetMesh& mesh,
                              const std::vector<VtkField>& point_data,
                              const std::vector<VtkField>& cell_data) {
  const bool legacy = EndsWith(path, ".vtk");
  if (!legacy && !EndsWith(path, ".vtu")) {
    return Status::Error(path + ": unknown VTK extension (use .vtk or .vtu)");
  }
  if (Status s = CheckFields(path, point_data, "point", mesh.num_vertices()); !s.ok()) return s;
  if (Status s = CheckFields(path, cell_data, "cell", mesh.num_tets()); !s.ok()) return s;
  return legacy ? Legacy(mesh, point_data, cell_data) : Xml(mesh, point_data, cell_data);
}

Status WriteVtk(const std::string& path, const TetMesh& mesh,
                const std::vector<VtkField>& point_data, const std::vector<VtkField>& cell_data) {
  StatusOr<std::string> contents = VtkText(path, mesh, point_data, cell_data);
  if (!contents.ok()) return contents.status();
  return WriteFilesAtomically({{path, contents.value()}});
}

}  // namespace deformplan
