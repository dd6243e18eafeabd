#include "core/base/binary_io.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glog/logging.h>

namespace deformplan {

void BinaryWriter::WriteRaw(const void* data, size_t size) {
  bytes_.append(static_cast<const char*>(data), size);
}
void BinaryWriter::WriteU32(uint32_t value) { WriteRaw(&value, sizeof value); }
void BinaryWriter::WriteU64(uint64_t value) { WriteRaw(&value, sizeof value); }
void BinaryWriter::WriteF64(double value) { WriteRaw(&value, sizeof value); }
void BinaryWriter::WriteString(const std::string& value) {
  WriteU64(value.size());
  WriteRaw(value.data(), value.size());
}
void BinaryWriter::WriteMatrix(const Eigen::MatrixXd& m) {
  WriteU64(static_cast<uint64_t>(m.rows()));
  WriteU64(static_cast<uint64_t>(m.cols()));
  WriteRaw(m.data(), sizeof(double) * static_cast<size_t>(m.size()));
}
void BinaryWriter::WriteIntMatrix(const Eigen::MatrixXi& m) {
  WriteU64(static_cast<uint64_t>(m.rows()));
  WriteU64(static_cast<uint64_t>(m.cols()));
  WriteRaw(m.data(), sizeof(int) * static_cast<size_t>(m.size()));
}

Status BinaryReader::ReadRaw(const char* field, void* data, size_t size) {
  if (size > remaining())
    return Status::Error(std::string("truncated data while reading '") + field + "'");
  if (size == 0) return Status::Ok();  // An empty matrix's data() may be null: no memcpy.
  std::memcpy(data, bytes_.data() + offset_, size);
  offset_ += size;
  return Status::Ok();
}
Status BinaryReader::ReadU32(const char* field, uint32_t* value) {
  return ReadRaw(field, value, sizeof *value);
}
Status BinaryReader::ReadU64(const char* field, uint64_t* value) {
  return ReadRaw(field, value, sizeof *value);
}
Status BinaryReader::ReadF64(const char* field, double* value) {
  return ReadRaw(field, value, sizeof *value);
}
Status BinaryReader::ReadString(const char* field, std::string* value) {
  uint64_t size = 0;
  if (Status s = ReadU64(field, &size); !s.ok()) return s;
  if (size > remaining())
    return Status::Error(std::string("truncated data while reading '") + field + "'");
  value->assign(bytes_.data() + offset_, size);
  offset_ += size;
  return Status::Ok();
}
Status BinaryReader::ReadShape(const char* field, size_t element_size, uint64_t* rows,
                               uint64_t* cols) {
  if (Status s = ReadU64(field, rows); !s.ok()) return s;
  if (Status s = ReadU64(field, cols); !s.ok()) return s;
  // Divide instead of multiplying so that corrupt, huge sizes cannot overflow the check.
  // An empty matrix has no bytes to bound its other dimension, yet every loop over it (an
  // allFinite check, a copy) visits that dimension: a corrupt 0 × 2⁶⁰ would hang the reader.
  const uint64_t largest = std::max(*rows, *cols);
  const bool empty = *rows == 0 || *cols == 0;
  if ((!empty && *cols > remaining() / element_size / *rows) ||
      (empty && largest > kMaxEmptyMatrixDimension))
    return Status::Error(std::string("truncated or corrupt matrix '") + field + "' (" +
                         std::to_string(*rows) + " x " + std::to_string(*cols) + ")");
  return Status::Ok();
}
Status BinaryReader::ReadMatrix(const char* field, Eigen::MatrixXd* m) {
  uint64_t rows = 0, cols = 0;
  if (Status s = ReadShape(field, sizeof(double), &rows, &cols); !s.ok()) return s;
  m->resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  return ReadRaw(field, m->data(), sizeof(double) * rows * cols);
}
Status BinaryReader::ReadIntMatrix(const char* field, Eigen::MatrixXi* m) {
  uint64_t rows = 0, cols = 0;
  if (Status s = ReadShape(field, sizeof(int), &rows, &cols); !s.ok()) return s;
  m->resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  return ReadRaw(field, m->data(), sizeof(int) * rows * cols);
}

namespace {
constexpr size_t kMagicSize = 16;
constexpr size_t kFrameHeaderSize = kMagicSize + sizeof(uint32_t) + 2 * sizeof(uint64_t);
}  // namespace

std::string FrameBinaryFile(const BinaryFileFormat& format, const std::string& payload) {
  BinaryWriter header;
  header.WriteU32(format.version);
  header.WriteU64(payload.size());
  header.WriteU64(Fnv1a64(payload.data(), payload.size()));
  return std::string(format.magic, kMagicSize) + header.bytes() + payload;
}

StatusOr<std::string> UnframeBinaryFile(const BinaryFileFormat& format, const std::string& bytes,
                                        const std::string& name) {
  const std::string kind = format.kind;
  if (bytes.size() < kFrameHeaderSize || std::memcmp(bytes.data(), format.magic, kMagicSize) != 0)
    return Status::Error(name + ": not a deformplan " + kind + " (bad magic)");
  const std::string header_bytes = bytes.substr(kMagicSize, kFrameHeaderSize - kMagicSize);
  BinaryReader header(header_bytes);
  uint32_t version = 0;
  uint64_t payload_size = 0, checksum = 0;
  // The header is all there (size checked above), so these reads cannot fail.
  CHECK(header.ReadU32("version", &version).ok());
  CHECK(header.ReadU64("payload_size", &payload_size).ok());
  CHECK(header.ReadU64("checksum", &checksum).ok());
  if (version != format.version)
    return Status::Error(name + ": " + kind + " format version " + std::to_string(version) +
                         ", this build reads version " + std::to_string(format.version) +
                         format.stale_hint);
  if (bytes.size() - kFrameHeaderSize != payload_size)
    return Status::Error(name + ": truncated " + kind + " (" +
                         std::to_string(bytes.size() - kFrameHeaderSize) + " of " +
                         std::to_string(payload_size) + " payload bytes)");
  std::string payload = bytes.substr(kFrameHeaderSize);
  if (Fnv1a64(payload.data(), payload.size()) != checksum)
    return Status::Error(name + ": checksum mismatch: the " + kind + " is corrupt");
  return payload;
}

uint64_t Fnv1a64(const char* data, size_t size) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

StatusOr<std::string> ReadWholeFile(const std::string& path, std::uintmax_t max_bytes) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status))
    return Status::Error(path + ": no such file");
  if (std::filesystem::is_directory(status)) return Status::Error(path + ": is a directory, not a file");
  if (!std::filesystem::is_regular_file(status))
    return Status::Error(path + ": not a regular file (a device, pipe or socket)");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return Status::Error(path + ": cannot read its size: " + error.message());
  if (size > max_bytes) {
    return Status::Error(path + ": " + std::to_string(size) + " bytes, more than the limit of " +
                         std::to_string(max_bytes) + " for this kind of file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) return Status::Error(path + ": read failed");
  return contents.str();
}

StatusOr<uint64_t> FileChecksum(const std::string& path) {
  StatusOr<std::string> bytes = ReadWholeFile(path);
  if (!bytes.ok()) return bytes.status();
  return Fnv1a64(bytes.value().data(), bytes.value().size());
}

}  // namespace deformplan
