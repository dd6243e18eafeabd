#include "core/body/body_file.h"

#include <cmath>
#include <cstring>

#include "core/base/atomic_file.h"
#include "core/base/binary_io.h"

namespace deformplan {

BinaryFileFormat BodyFileFormat() {
  return {"DEFORMPLAN-BODY", kBodyFileVersion, "body file", "; re-run deformplan_precompute"};
}

namespace {

void WriteCubature(const StoredCubature& set, BinaryWriter* out) {
  out->WriteString(set.name);
  out->WriteIntMatrix(set.indices);
  out->WriteMatrix(set.weights);
  out->WriteF64(set.fraction);
  out->WriteF64(set.heldout_error);
}

Status ReadCubature(BinaryReader* in, StoredCubature* set) {
  Eigen::MatrixXi indices;
  Eigen::MatrixXd weights;
  if (Status s = in->ReadString("cubature.name", &set->name); !s.ok()) return s;
  if (Status s = in->ReadIntMatrix("cubature.indices", &indices); !s.ok()) return s;
  if (Status s = in->ReadMatrix("cubature.weights", &weights); !s.ok()) return s;
  if (indices.cols() != 1 || weights.cols() != 1 || indices.rows() != weights.rows())
    return Status::Error("cubature set '" + set->name + "' has mismatched indices and weights");
  set->indices = indices.col(0);
  set->weights = weights.col(0);
  if (Status s = in->ReadF64("cubature.fraction", &set->fraction); !s.ok()) return s;
  return in->ReadF64("cubature.heldout_error", &set->heldout_error);
}

std::string SerializePayload(const Body& body) {
  BinaryWriter out;
  out.WriteString(body.source_mesh);
  out.WriteU64(body.source_mesh_checksum);
  out.WriteMatrix(body.mesh.rest);
  out.WriteIntMatrix(body.mesh.tets);
  out.WriteU32(body.embedding.has_value() ? 1 : 0);
  if (body.embedding) {
    out.WriteMatrix(body.embedding->surface.vertices);
    out.WriteIntMatrix(body.embedding->surface.triangles);
    out.WriteIntMatrix(body.embedding->tet);
    out.WriteMatrix(body.embedding->barycentric);
  }
  out.WriteF64(body.material.youngs_modulus);
  out.WriteF64(body.material.poisson_ratio);
  out.WriteF64(body.material.density);
  out.WriteMatrix(body.eigenvalues);
  out.WriteMatrix(body.modes);
  out.WriteMatrix(body.extended_basis);
  out.WriteU64(body.cubature.size());
  for (const StoredCubature& set : body.cubature) WriteCubature(set, &out);
  return out.bytes();
}

// A stored vector is an n × 1 matrix; any other shape (e.g. a block of zero columns, whose
// col(0) would read past its end) is refused.
Status CheckColumn(const char* field, Eigen::Index cols) {
  if (cols == 1) return Status::Ok();
  return Status::Error(std::string("field '") + field + "' has " + std::to_string(cols) +
                       " columns, expected 1");
}

Status CheckRows(const char* field, Eigen::Index rows, Eigen::Index expected) {
  if (rows == expected) return Status::Ok();
  return Status::Error(std::string("field '") + field + "' has " + std::to_string(rows) +
                       " rows, expected " + std::to_string(expected));
}

// Index ranges and shapes that must agree across fields, and values every stage needs: a body
// with a valid checksum may still have been written by a buggy or hostile program.
Status CheckConsistency(const Body& body) {
  const int num_vertices = body.mesh.num_vertices();
  const int num_tets = body.mesh.num_tets();
  if (num_tets < 1 || num_vertices < 4)
    return Status::Error("field 'mesh' has " + std::to_string(num_vertices) + " vertices and " +
                         std::to_string(num_tets) + " tets, expected at least 4 and 1");
  if (!body.mesh.rest.allFinite()) return Status::Error("field 'mesh.rest' is not finite");
  const Material& m = body.material;
  if (!(std::isfinite(m.youngs_modulus) && m.youngs_modulus > 0 && m.poisson_ratio > -1 &&
        m.poisson_ratio < 0.5 && std::isfinite(m.density) && m.density > 0))
    return Status::Error("field 'material' is not a valid material");
  if (body.eigenvalues.size() < 1 || body.modes.cols() != body.eigenvalues.size())
    return Status::Error("field 'eigenvalues' has " + std::to_string(body.eigenvalues.size()) +
                         " entries and 'modes' " + std::to_string(body.modes.cols()) +
                         " columns, expected the same number, at least 1");
  if (!body.eigenvalues.allFinite() || !body.modes.allFinite() ||
      !body.extended_basis.allFinite())
    return Status::Error("field 'eigenvalues', 'modes' or 'extended_basis' is not finite");
  if (body.extended_basis.size() > 0 && body.extended_basis.cols() < body.modes.cols())
    return Status::Error("field 'extended_basis' has " +
                         std::to_string(body.extended_basis.cols()) + " columns, fewer than the " +
                         std::to_string(body.modes.cols()) + " modes");
  if (body.mesh.tets.size() > 0 &&
      (body.mesh.tets.minCoeff() < 0 || body.mesh.tets.maxCoeff() >= num_vertices))
    return Status::Error("field 'mesh.tets' has a corner index outside [0, " +
                         std::to_string(num_vertices) + ")");
  if (body.embedding) {
    const SurfaceEmbedding& e = *body.embedding;
    if (e.tet.size() != e.surface.num_vertices() || e.barycentric.cols() != e.tet.size())
      return Status::Error("field 'embedding' has inconsistent vertex counts");
    if (e.tet.size() > 0 && (e.tet.minCoeff() < 0 || e.tet.maxCoeff() >= num_tets))
      return Status::Error("field 'embedding.tet' has a tet index outside [0, " +
                           std::to_string(num_tets) + ")");
  }
  if (body.modes.size() > 0 && (body.modes.rows() != 3 * num_vertices ||
                                body.modes.cols() != body.eigenvalues.size()))
    return Status::Error("field 'modes' is " + std::to_string(body.modes.rows()) + " x " +
                         std::to_string(body.modes.cols()) + ", expected " +
                         std::to_string(3 * num_vertices) + " x " +
                         std::to_string(body.eigenvalues.size()));
  if (body.extended_basis.size() > 0 && body.extended_basis.rows() != 3 * num_vertices)
    return Status::Error("field 'extended_basis' has " +
                         std::to_string(body.extended_basis.rows()) + " rows, expected " +
                         std::to_string(3 * num_vertices));
  for (const StoredCubature& set : body.cubature) {
    // The sets the precompute trains index elements (reconstruction) or vertices (kinetic).
    const int items = set.name == "reconstruction" ? num_tets : num_vertices;
    if (set.indices.size() > 0 && (set.indices.minCoeff() < 0 || set.indices.maxCoeff() >= items))
      return Status::Error("cubature set '" + set.name + "' has an index outside [0, " +
                           std::to_string(items) + ")");
    if (!set.weights.allFinite() || (set.weights.size() > 0 && set.weights.minCoeff() < 0))
      return Status::Error("cubature set '" + set.name + "' has a negative or non-finite weight");
  }
  return Status::Ok();
}

Status ParsePayload(const std::string& payload, Body* body) {
  BinaryReader in(payload);
  Eigen::MatrixXd m;
  Eigen::MatrixXi mi;
  if (Status s = in.ReadString("source_mesh", &body->source_mesh); !s.ok()) return s;
  if (Status s = in.ReadU64("source_mesh_checksum", &body->source_mesh_checksum); !s.ok())
    return s;
  if (Status s = in.ReadMatrix("mesh.rest", &m); !s.ok()) return s;
  if (Status s = CheckRows("mesh.rest", m.rows(), 3); !s.ok()) return s;
  body->mesh.rest = m;
  if (Status s = in.ReadIntMatrix("mesh.tets", &mi); !s.ok()) return s;
  if (Status s = CheckRows("mesh.tets", mi.rows(), 4); !s.ok()) return s;
  body->mesh.tets = mi;
  uint32_t has_embedding = 0;
  if (Status s = in.ReadU32("embedding", &has_embedding); !s.ok()) return s;
  if (has_embedding) {
    SurfaceEmbedding e;
    if (Status s = in.ReadMatrix("embedding.vertices", &m); !s.ok()) return s;
    if (Status s = CheckRows("embedding.vertices", m.rows(), 3); !s.ok()) return s;
    e.surface.vertices = m;
    if (Status s = in.ReadIntMatrix("embedding.triangles", &mi); !s.ok()) return s;
    if (Status s = CheckRows("embedding.triangles", mi.rows(), 3); !s.ok()) return s;
    e.surface.triangles = mi;
    if (Status s = in.ReadIntMatrix("embedding.tet", &mi); !s.ok()) return s;
    if (Status s = CheckColumn("embedding.tet", mi.cols()); !s.ok()) return s;
    e.tet = mi.col(0);
    if (Status s = in.ReadMatrix("embedding.barycentric", &m); !s.ok()) return s;
    if (Status s = CheckRows("embedding.barycentric", m.rows(), 4); !s.ok()) return s;
    e.barycentric = m;
    body->embedding = std::move(e);
  }
  if (Status s = in.ReadF64("material.youngs_modulus", &body->material.youngs_modulus); !s.ok())
    return s;
  if (Status s = in.ReadF64("material.poisson_ratio", &body->material.poisson_ratio); !s.ok())
    return s;
  if (Status s = in.ReadF64("material.density", &body->material.density); !s.ok()) return s;
  if (Status s = in.ReadMatrix("eigenvalues", &m); !s.ok()) return s;
  if (Status s = CheckColumn("eigenvalues", m.cols()); !s.ok()) return s;
  body->eigenvalues = m.col(0);
  if (Status s = in.ReadMatrix("modes", &body->modes); !s.ok()) return s;
  if (Status s = in.ReadMatrix("extended_basis", &body->extended_basis); !s.ok()) return s;
  uint64_t num_sets = 0;
  if (Status s = in.ReadU64("cubature", &num_sets); !s.ok()) return s;
  if (num_sets > in.remaining()) return Status::Error("corrupt cubature set count");
  body->cubature.resize(num_sets);
  for (StoredCubature& set : body->cubature)
    if (Status s = ReadCubature(&in, &set); !s.ok()) return s;
  if (in.remaining() != 0)
    return Status::Error(std::to_string(in.remaining()) + " unexpected bytes after the payload");
  return CheckConsistency(*body);
}

}  // namespace

std::string SerializeBody(const Body& body) {
  return FrameBinaryFile(BodyFileFormat(), SerializePayload(body));
}

StatusOr<Body> DeserializeBody(const std::string& bytes, const std::string& name) {
  StatusOr<std::string> payload = UnframeBinaryFile(BodyFileFormat(), bytes, name);
  if (!payload.ok()) return payload.status();
  Body body;
  if (Status s = ParsePayload(payload.value(), &body); !s.ok())
    return Status::Error(name + ": " + s.message());
  return body;
}

Status SaveBody(const Body& body, const std::string& path) {
  return WriteFilesAtomically({{path, SerializeBody(body)}});
}

StatusOr<Body> LoadBody(const std::string& path) {
  StatusOr<std::string> bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  return DeserializeBody(bytes.value(), path);
}

}  // namespace deformplan
