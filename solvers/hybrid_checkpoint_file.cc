#include "solvers/hybrid_checkpoint_file.h"

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/binary_io.h"


namespace deformplan {

BinaryFileFormat HybridCheckpointFileFormat() { return {"DEFORMPLAN-CKPT", 1, "checkpoint"}; }

namespace {
// Far above any plan (frames, candidates, log rows), far below what a corrupt count could ask.
constexpr uint32_t kMaxCount = 1u << 24;

// Ints go through their two's-complement bits (a period candidate's last_chosen may be < 0).
void WriteInt(BinaryWriter* out, int value) { out->WriteU32(static_cast<uint32_t>(value)); }

Status ReadInt(BinaryReader* in, const char* field, int* value) {
  uint32_t bits = 0;
  if (Status s = in->ReadU32(field, &bits); !s.ok()) return s;
  *value = static_cast<int>(static_cast<int32_t>(bits));
  return Status::Ok();
}

Status ReadCount(BinaryReader* in, const char* field, uint32_t* count) {
  if (Status s = in->ReadU32(field, count); !s.ok()) return s;
  if (*count > kMaxCount)
    return Status::Error(std::string("implausible count ") + std::to_string(*count) + " of '" +
                         field + "'");
  return Status::Ok();
}

Status ReadFinite(BinaryReader* in, const char* field, double* value) {
  if (Status s = in->ReadF64(field, value); !s.ok()) return s;
  if (!std::isfinite(*value)) return Status::Error(std::string("'") + field + "' is not finite");
  return Status::Ok();
}

Status ReadFiniteMatrix(BinaryReader* in, const char* field, Eigen::MatrixXd* m) {
  if (Status s = in->ReadMatrix(field, m); !s.ok()) return s;
  if (!m->allFinite()) return Status::Error(std::string("'") + field + "' is not finite");
  return Status::Ok();
}

Status ReadVector(BinaryReader* in, const char* field, Eigen::VectorXd* v) {
  Eigen::MatrixXd m;
  if (Status s = ReadFiniteMatrix(in, field, &m); !s.ok()) return s;
  if (m.cols() != 1 && m.size() != 0)
    return Status::Error(std::string("'") + field + "' is not a column vector");
  *v = Eigen::Map<const Eigen::VectorXd>(m.data(), m.size());
  return Status::Ok();
}

void WriteIndexLists(BinaryWriter* out, const std::vector<std::vector<int>>& lists) {
  out->WriteU32(static_cast<uint32_t>(lists.size()));
  for (const std::vector<int>& list : lists) {
    out->WriteU32(static_cast<uint32_t>(list.size()));
    for (int index : list) WriteInt(out, index);
  }
}

Status ReadIndexLists(BinaryReader* in, const char* field, std::vector<std::vector<int>>* lists) {
  uint32_t count = 0;
  if (Status s = ReadCount(in, field, &count); !s.ok()) return s;
  lists->assign(count, {});
  for (std::vector<int>& list : *lists) {
    uint32_t size = 0;
    if (Status s = ReadCount(in, field, &size); !s.ok()) return s;
    if (size > in->remaining() / sizeof(uint32_t))
      return Status::Error(std::string("truncated data while reading '") + field + "'");
    list.resize(size);
    for (int& index : list)
      if (Status s = ReadInt(in, field, &index); !s.ok()) return s;
  }
  return Status::Ok();
}

void WriteLogRow(BinaryWriter* out, const OuterIterationLog& row) {
  WriteInt(out, row.iteration);
  out->WriteF64(row.total_cost);
  out->WriteU32(static_cast<uint32_t>(row.terms.size()));
  for (const auto& [term, value] : row.terms) {
    out->WriteU32(static_cast<uint32_t>(term));
    out->WriteF64(value);
  }
  out->WriteF64(row.dmp_cost);
  for (int value : {row.contacts, row.contacts_added, row.contacts_removed, row.self_contacts,
                    row.candidates, row.qcqp_failures})
    WriteInt(out, value);
  for (double value : {row.tau, row.seconds_controller, row.seconds_forces,
                       row.seconds_trajectory, row.seconds_total})
    out->WriteF64(value);
  out->WriteString(row.event);
}

Status ReadLogRow(BinaryReader* in, OuterIterationLog* row) {
  if (Status s = ReadInt(in, "log.iteration", &row->iteration); !s.ok()) return s;
  if (Status s = ReadFinite(in, "log.total_cost", &row->total_cost); !s.ok()) return s;
  uint32_t terms = 0;
  if (Status s = ReadCount(in, "log.terms", &terms); !s.ok()) return s;
  for (uint32_t t = 0; t < terms; ++t) {
    uint32_t term = 0;
    double value = 0;
    if (Status s = in->ReadU32("log.term", &term); !s.ok()) return s;
    if (term > static_cast<uint32_t>(PlanTerm::kWaypoints))
      return Status::Error("unknown cost term " + std::to_string(term) + " in the log");
    if (Status s = ReadFinite(in, "log.term_cost", &value); !s.ok()) return s;
    row->terms[static_cast<PlanTerm>(term)] = value;
  }
  if (Status s = ReadFinite(in, "log.dmp_cost", &row->dmp_cost); !s.ok()) return s;
  for (int* value : {&row->contacts, &row->contacts_added, &row->contacts_removed,
                     &row->self_contacts, &row->candidates, &row->qcqp_failures})
    if (Status s = ReadInt(in, "log.counts", value); !s.ok()) return s;
  for (double* value : {&row->tau, &row->seconds_controller, &row->seconds_forces,
                        &row->seconds_trajectory, &row->seconds_total})
    if (Status s = ReadFinite(in, "log.seconds", value); !s.ok()) return s;
  return in->ReadString("log.event", &row->event);
}

void WriteController(BinaryWriter* out, const ControllerStepState& controller) {
  out->WriteMatrix(controller.w);
  out->WriteU32(static_cast<uint32_t>(controller.candidates.size()));
  for (const PeriodCandidate& candidate : controller.candidates) {
    out->WriteMatrix(candidate.w);
    out->WriteF64(candidate.cost);
    WriteInt(out, candidate.last_chosen);
  }
  WriteInt(out, controller.last_iteration);
  out->WriteMatrix(controller.controls);
  out->WriteU32(controller.stepped ? 1 : 0);
  out->WriteU32(controller.fitted ? 1 : 0);
}

Status ReadFlag(BinaryReader* in, const char* field, bool* flag) {
  uint32_t bits = 0;
  if (Status s = in->ReadU32(field, &bits); !s.ok()) return s;
  if (bits > 1) return Status::Error(std::string("'") + field + "' is not 0 or 1");
  *flag = bits == 1;
  return Status::Ok();
}

Status ReadController(BinaryReader* in, ControllerStepState* controller) {
  if (Status s = ReadVector(in, "controller.w", &controller->w); !s.ok()) return s;
  uint32_t count = 0;
  if (Status s = ReadCount(in, "controller.candidates", &count); !s.ok()) return s;
  for (uint32_t k = 0; k < count; ++k) {
    PeriodCandidate candidate;
    if (Status s = ReadVector(in, "candidate.w", &candidate.w); !s.ok()) return s;
    // Infinite before a candidate's first run, never NaN.
    if (Status s = in->ReadF64("candidate.cost", &candidate.cost); !s.ok()) return s;
    if (std::isnan(candidate.cost)) return Status::Error("'candidate.cost' is NaN");
    if (Status s = ReadInt(in, "candidate.last_chosen", &candidate.last_chosen); !s.ok())
      return s;
    controller->candidates.push_back(std::move(candidate));
  }
  if (Status s = ReadInt(in, "controller.last_iteration", &controller->last_iteration); !s.ok())
    return s;
  if (Status s = ReadFiniteMatrix(in, "controller.controls", &controller->controls); !s.ok())
    return s;
  if (Status s = ReadFlag(in, "controller.stepped", &controller->stepped); !s.ok()) return s;
  return ReadFlag(in, "controller.fitted", &controller->fitted);
}

std::string SerializePayload(const CheckpointProvenance& provenance,
                             const HybridCheckpoint& checkpoint) {
  BinaryWriter out;
  out.WriteString(provenance.scene);
  out.WriteU64(provenance.body_hash);
  out.WriteString(provenance.settings);
  WriteInt(&out, checkpoint.next_iteration);
  out.WriteMatrix(checkpoint.frames);
  out.WriteMatrix(checkpoint.state.dmp_targets);
  out.WriteU32(static_cast<uint32_t>(checkpoint.state.forces.size()));
  for (const Eigen::Matrix3Xd& forces : checkpoint.state.forces) out.WriteMatrix(forces);
  WriteIndexLists(&out, checkpoint.state.contacts);
  WriteController(&out, checkpoint.controller);
  out.WriteU32(static_cast<uint32_t>(checkpoint.warm_starts.size()));
  for (const std::optional<QcqpWarmStart>& warm : checkpoint.warm_starts) {
    out.WriteU32(warm ? 1 : 0);
    if (!warm) continue;
    out.WriteMatrix(warm->forces);
    out.WriteMatrix(warm->conic_duals);
  }
  out.WriteU32(static_cast<uint32_t>(checkpoint.log.size()));
  for (const OuterIterationLog& row : checkpoint.log) WriteLogRow(&out, row);
  out.WriteF64(checkpoint.wall_seconds);
  return out.bytes();
}

Status ParsePayload(const std::string& payload, CheckpointFile* file) {
  BinaryReader in(payload);
  CheckpointProvenance& provenance = file->provenance;
  HybridCheckpoint& checkpoint = file->checkpoint;
  if (Status s = in.ReadString("scene", &provenance.scene); !s.ok()) return s;
  if (Status s = in.ReadU64("body_hash", &provenance.body_hash); !s.ok()) return s;
  if (Status s = in.ReadString("settings", &provenance.settings); !s.ok()) return s;
  if (Status s = ReadInt(&in, "next_iteration", &checkpoint.next_iteration); !s.ok()) return s;
  if (checkpoint.next_iteration < 1)
    return Status::Error("next_iteration " + std::to_string(checkpoint.next_iteration) +
                         " is not positive");
  if (Status s = ReadFiniteMatrix(&in, "frames", &checkpoint.frames); !s.ok()) return s;
  if (Status s = ReadFiniteMatrix(&in, "dmp_targets", &checkpoint.state.dmp_targets); !s.ok())
    return s;
  uint32_t count = 0;
  if (Status s = ReadCount(&in, "forces", &count); !s.ok()) return s;
  for (uint32_t i = 0; i < count; ++i) {
    Eigen::MatrixXd forces;
    if (Status s = ReadFiniteMatrix(&in, "forces", &forces); !s.ok()) return s;
    if (forces.rows() != 3) return Status::Error("contact forces without 3 rows");
    checkpoint.state.forces.push_back(forces);
  }
  if (Status s = ReadIndexLists(&in, "contacts", &checkpoint.state.contacts); !s.ok()) return s;
  if (Status s = ReadController(&in, &checkpoint.controller); !s.ok()) return s;
  if (Status s = ReadCount(&in, "warm_starts", &count); !s.ok()) return s;
  checkpoint.warm_starts.resize(count);
  for (std::optional<QcqpWarmStart>& warm : checkpoint.warm_starts) {
    bool present = false;
    if (Status s = ReadFlag(&in, "warm_start", &present); !s.ok()) return s;
    if (!present) continue;
    warm.emplace();
    if (Status s = ReadVector(&in, "warm_start.forces", &warm->forces); !s.ok()) return s;
    if (Status s = ReadVector(&in, "warm_start.conic_duals", &warm->conic_duals); !s.ok())
      return s;
  }
  if (Status s = ReadCount(&in, "log", &count); !s.ok()) return s;
  checkpoint.log.resize(count);
  for (OuterIterationLog& row : checkpoint.log)
    if (Status s = ReadLogRow(&in, &row); !s.ok()) return s;
  if (Status s = ReadFinite(&in, "wall_seconds", &checkpoint.wall_seconds); !s.ok()) return s;
  if (in.remaining() != 0)
    return Status::Error(std::to_string(in.remaining()) + " bytes after the last field");
  return Status::Ok();
}

// The first key path (a.b.c, [i] for array entries) at which two JSON values differ, with both
// values; "" when they are equal.
std::string FirstDifference(const nlohmann::json& stored, const nlohmann::json& current,
                            const std::string& path) {
  if (stored == current) return "";
  if (stored.is_object() && current.is_object()) {
    for (const auto& [key, value] : stored.items()) {
      const std::string at = path.empty() ? key : path + "." + key;
      if (!current.contains(key)) return at + " is only in the checkpoint";
      if (std::string why = FirstDifference(value, current[key], at); !why.empty()) return why;
    }
    for (const auto& [key, value] : current.items())
      if (!stored.contains(key)) return (path.empty() ? key : path + "." + key) + " is new";
  }
  if (stored.is_array() && current.is_array() && stored.size() == current.size())
    for (size_t i = 0; i < stored.size(); ++i)
      if (std::string why = FirstDifference(stored[i], current[i],
                                            path + "[" + std::to_string(i) + "]");
          !why.empty())
        return why;
  return path + " is " + current.dump() + " here, " + stored.dump() + " in the checkpoint";
}

}  // namespace

std::string SerializeHybridCheckpoint(const CheckpointProvenance& provenance,
                                      const HybridCheckpoint& checkpoint) {
  return FrameBinaryFile(HybridCheckpointFileFormat(), SerializePayload(provenance, checkpoint));
}

StatusOr<CheckpointFile> DeserializeHybridCheckpoint(const std::string& bytes,
                                                     const std::string& name) {
  StatusOr<std::string> payload = UnframeBinaryFile(HybridCheckpointFileFormat(), bytes, name);
  if (!payload.ok()) return payload.status();
  CheckpointFile file;
  if (Status s = ParsePayload(payload.value(), &file); !s.ok())
    return Status::Error(name + ": " + s.message());
  return file;
}

Status CheckCheckpointProvenance(const CheckpointProvenance& stored,
                                 const CheckpointProvenance& current, const std::string& name) {
  if (stored.scene != current.scene) {
    const nlohmann::json a = nlohmann::json::parse(stored.scene, nullptr, false);
    const nlohmann::json b = nlohmann::json::parse(current.scene, nullptr, false);
    return Status::Error(name + ": made from another scene (after flag overrides): " +
                         (a.is_discarded() || b.is_discarded() ? std::string("not JSON")
                                                               : FirstDifference(a, b, "")));
  }
  if (stored.body_hash != current.body_hash)
    return Status::Error(name + ": made with another body than this run's");
  if (stored.settings != current.settings)
    return Status::Error(name + ": made with other settings: checkpoint [" + stored.settings +
                         "], this run [" + current.settings + "]");
  return Status::Ok();
}

}  // namespace deformplan
