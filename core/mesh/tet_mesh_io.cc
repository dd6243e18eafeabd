#include "core/mesh/tet_mesh_io.h"

#include <glog/logging.h>

#include <Eigen/Dense>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "core/base/atomic_file.h"

namespace deformplan {
namespace {

// Splits a TetGen file into the whitespace-separated tokens of its data lines, remembering the
// line number for error messages.
class TetGenLineReader {
 public:
  explicit TetGenLineReader(std::string path) : path_(std::move(path)), in_(path_) {}

  bool is_open() const { return static_cast<bool>(in_); }
  const std::string& path() const { return path_; }

  // Reads the next line with data into `tokens`; false at end of file.
  bool Next(std::vector<std::string>* tokens) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_number_;
      line.erase(std::min(line.find('#'), line.size()));
      std::istringstream words(line);
      tokens->clear();
      for (std::string w; words >> w;) tokens->push_back(w);
      if (!tokens->empty()) return true;
    }
    return false;
  }

  // "<path>:<line>: <reason>".
  Status Error(const std::string& reason) const {
    return Status::Error(path_ + ":" + std::to_string(line_number_) + ": " + reason);
  }

 private:
  std::string path_;
  std::ifstream in_;
  int line_number_ = 0;
};

bool ParseDouble(const std::string& token, double* value) {
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0' && errno != ERANGE;
}

bool ParseInt(const std::string& token, int* value) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(token.c_str(), &end, 10);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE) return false;
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) return false;
  *value = static_cast<int>(v);
  return true;
}

// Parses tokens[i] as an int named `field`, or returns why not.
Status ReadInt(const TetGenLineReader& reader, const std::vector<std::string>& tokens, size_t i,
               const std::string& field, int* value) {
  if (!ParseInt(tokens[i], value)) {
    return reader.Error("expected an integer " + field + ", got '" + tokens[i] + "'");
  }
  return Status::Ok();
}

Status ReadDouble(const TetGenLineReader& reader, const std::vector<std::string>& tokens, size_t i,
                  const std::string& field, double* value) {
  if (!ParseDouble(tokens[i], value)) {
    return reader.Error("expected a number " + field + ", got '" + tokens[i] + "'");
  }
  return Status::Ok();
}

// Reads a header line of `min_fields` to `values->size()` non-negative integers; missing
// trailing fields keep the defaults already in `values`, as TetGen allows.
Status ReadHeader(TetGenLineReader* reader, const std::vector<std::string>& names,
                  size_t min_fields, std::vector<int>* values) {
  std::vector<std::string> tokens;
  if (!reader->Next(&tokens)) return reader->Error("the file has no header line");
  if (tokens.size() < min_fields || tokens.size() > values->size()) {
    return reader->Error("the header must have " + std::to_string(min_fields) + " to " +
                         std::to_string(values->size()) + " values, got " +
                         std::to_string(tokens.size()));
  }
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (Status s = ReadInt(*reader, tokens, i, names[i], &(*values)[i]); !s.ok()) return s;
    if ((*values)[i] < 0) return reader->Error(names[i] + " must not be negative");
  }
  return Status::Ok();
}

// Reads a data line with exactly `expected` tokens, the first being the item's index, which
// must equal `first_index + item` (`*first_index` < 0: this line sets it, to 0 or 1).
Status ReadItemLine(TetGenLineReader* reader, const std::string& kind, int item, int count,
                    size_t expected, int* first_index, std::vector<std::string>* tokens) {
  if (!reader->Next(tokens)) {
    return reader->Error("the file ends after " + std::to_string(item) + " of " +
                         std::to_string(count) + " " + kind + "s");
  }
  if (tokens->size() != expected) {
    return reader->Error("a " + kind + " line must have " + std::to_string(expected) +
                         " values, got " + std::to_string(tokens->size()));
  }
  int index = 0;
  if (Status s = ReadInt(*reader, *tokens, 0, kind + " index", &index); !s.ok()) return s;
  if (*first_index < 0) {
    if (index != 0 && index != 1) {
      return reader->Error("the first " + kind + " index must be 0 or 1, got " +
                           std::to_string(index));
    }
    *first_index = index;
  }
  if (index != *first_index + item) {
    return reader->Error(kind + " index " + std::to_string(index) + " is out of sequence (" +
                         std::to_string(*first_index + item) + " expected)");
  }
  return Status::Ok();
}

Status ReadNodes(const std::string& path, TetGenMesh* data, int* first_index) {
  TetGenLineReader reader(path);
  if (!reader.is_open()) return Status::Error(path + ": cannot open: " + std::strerror(errno));
  std::vector<int> header = {0, 3, 0, 0};
  if (Status s = ReadHeader(&reader,
                            {"point count", "dimension", "attribute count", "boundary marker flag"},
                            1, &header);
      !s.ok()) {
    return s;
  }
  const int num_points = header[0], num_attributes = header[2];
  const bool has_markers = header[3] != 0;
  if (header[1] != 3) {
    return reader.Error("dimension must be 3, got " + std::to_string(header[1]));
  }
  if (num_points == 0) {
    return reader.Error("the point count is 0 (points kept in a .poly file are not read)");
  }
  if (header[3] > 1) return reader.Error("boundary marker flag must be 0 or 1");

  data->mesh.rest.resize(3, num_points);
  data->node_attributes.resize(num_attributes, num_points);
  data->node_markers.resize(has_markers ? num_points : 0);
  const size_t expected = 4 + num_attributes + (has_markers ? 1 : 0);
  std::vector<std::string> tokens;
  for (int p = 0; p < num_points; ++p) {
    if (Status s = ReadItemLine(&reader, "point", p, num_points, expected, first_index, &tokens);
        !s.ok()) {
      return s;
    }
    for (int k = 0; k < 3; ++k) {
      if (Status s = ReadDouble(reader, tokens, 1 + k, "coordinate", &data->mesh.rest(k, p));
          !s.ok()) {
        return s;
      }
    }
    for (int a = 0; a < num_attributes; ++a) {
      if (Status s = ReadDouble(reader, tokens, 4 + a, "attribute", &data->node_attributes(a, p));
          !s.ok()) {
        return s;
      }
    }
    if (has_markers) {
      if (Status s =
              ReadInt(reader, tokens, expected - 1, "boundary marker", &data->node_markers[p]);
          !s.ok()) {
        return s;
      }
    }
  }
  if (reader.Next(&tokens)) return reader.Error("unexpected data after the last point");
  return Status::Ok();
}

Status ReadElements(const std::string& path, int first_index, TetGenMesh* data) {
  TetGenLineReader reader(path);
  if (!reader.is_open()) return Status::Error(path + ": cannot open: " + std::strerror(errno));
  std::vector<int> header = {0, 4, 0};
  if (Status s = ReadHeader(
          &reader, {"tetrahedron count", "nodes per tetrahedron", "attribute count"}, 1, &header);
      !s.ok()) {
    return s;
  }
  const int num_tets = header[0], num_attributes = header[2];
  if (header[1] != 4) {
    return reader.Error("only 4-node tetrahedra are supported, got " + std::to_string(header[1]) +
                        " nodes per tetrahedron");
  }
  const int num_points = data->mesh.num_vertices();
  data->mesh.tets.resize(4, num_tets);
  data->tet_attributes.resize(num_attributes, num_tets);
  const size_t expected = 5 + num_attributes;
  std::vector<std::string> tokens;
  // The .ele numbering follows the .node base; only the tet indices' own sequence is checked.
  int first_tet_index = -1;
  for (int t = 0; t < num_tets; ++t) {
    if (Status s =
            ReadItemLine(&reader, "tetrahedron", t, num_tets, expected, &first_tet_index, &tokens);
        !s.ok()) {
      return s;
    }
    for (int k = 0; k < 4; ++k) {
      int corner = 0;
      if (Status s = ReadInt(reader, tokens, 1 + k, "corner index", &corner); !s.ok()) return s;
      if (corner < first_index || corner >= first_index + num_points) {
        return reader.Error("corner index " + std::to_string(corner) + " is not a point (" +
                            std::to_string(first_index) + " to " +
                            std::to_string(first_index + num_points - 1) + ")");
      }
      data->mesh.tets(k, t) = corner - first_index;
    }
    for (int a = 0; a < num_attributes; ++a) {
      if (Status s = ReadDouble(reader, tokens, 5 + a, "attribute", &data->tet_attributes(a, t));
          !s.ok()) {
        return s;
      }
    }
    Eigen::Matrix3d edges;
    for (int k = 0; k < 3; ++k) {
      edges.col(k) = data->mesh.rest.col(data->mesh.tets(k + 1, t)) -
                     data->mesh.rest.col(data->mesh.tets(0, t));
    }
    const double det = edges.determinant();
    if (det == 0) return reader.Error("tetrahedron " + tokens[0] + " has zero volume");
    if (det < 0) {
      std::swap(data->mesh.tets(2, t), data->mesh.tets(3, t));
      ++data->num_reoriented_tets;
    }
  }
  if (reader.Next(&tokens)) return reader.Error("unexpected data after the last tetrahedron");
  return Status::Ok();
}

}  // namespace

StatusOr<TetGenMesh> ReadTetGen(const std::string& basename) {
  TetGenMesh data;
  int first_index = -1;
  if (Status s = ReadNodes(basename + ".node", &data, &first_index); !s.ok()) return s;
  if (Status s = ReadElements(basename + ".ele", first_index, &data); !s.ok()) return s;
  return data;
}

Status WriteTetGen(const std::string& basename, const TetGenMesh& data) {
  const int nv = data.mesh.num_vertices(), ne = data.mesh.num_tets();
  CHECK(data.node_attributes.rows() == 0 || data.node_attributes.cols() == nv);
  CHECK(data.node_markers.size() == 0 || data.node_markers.size() == nv);
  CHECK(data.tet_attributes.rows() == 0 || data.tet_attributes.cols() == ne);
  const bool has_markers = data.node_markers.size() > 0;

  std::ostringstream node;
  node.precision(std::numeric_limits<double>::max_digits10);
  node << "# " << nv << " points, written by deformplan\n"
       << nv << " 3 " << data.node_attributes.rows() << " " << (has_markers ? 1 : 0) << "\n";
  for (int p = 0; p < nv; ++p) {
    node << p;
    for (int k = 0; k < 3; ++k) node << " " << data.mesh.rest(k, p);
    for (int a = 0; a < data.node_attributes.rows(); ++a) node << " " << data.node_attributes(a, p);
    if (has_markers) node << " " << data.node_markers[p];
    node << "\n";
  }

  std::ostringstream ele;
  ele.precision(std::numeric_limits<double>::max_digits10);
  ele << "# " << ne << " tetrahedra, written by deformplan\n"
      << ne << " 4 " << data.tet_attributes.rows() << "\n";
  for (int t = 0; t < ne; ++t) {
    ele << t;
    for (int k = 0; k < 4; ++k) {
      CHECK(data.mesh.tets(k, t) >= 0 && data.mesh.tets(k, t) < nv) << "tet " << t;
      ele << " " << data.mesh.tets(k, t);
    }
    for (int a = 0; a < data.tet_attributes.rows(); ++a) ele << " " << data.tet_attributes(a, t);
    ele << "\n";
  }
  return WriteFilesAtomically({{basename + ".node", node.str()}, {basename + ".ele", ele.str()}});
}

}  // namespace deformplan
