// Little-endian binary serialization with bounds-checked reads, and the framed file format of
// the body file and the optimizer checkpoint.
#ifndef DEFORMPLAN_CORE_BASE_BINARY_IO_H_
#define DEFORMPLAN_CORE_BASE_BINARY_IO_H_

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "core/base/status.h"

namespace deformplan {

// Appends values to an in-memory byte buffer.
class BinaryWriter {
 public:
  void WriteU32(uint32_t value);
  void WriteU64(uint64_t value);
  void WriteF64(double value);
  void WriteString(const std::string& value);
  // Rows, columns, then the column-major entries.
  void WriteMatrix(const Eigen::MatrixXd& m);
  void WriteIntMatrix(const Eigen::MatrixXi& m);

  const std::string& bytes() const { return bytes_; }

 private:
  void WriteRaw(const void* data, size_t size);
  std::string bytes_;
};

// Reads values back; every read fails cleanly (with the field name) past the end of the data
// or on an implausible size, instead of reading out of bounds.
class BinaryReader {
 public:
  // The largest dimension an empty matrix (rows or cols 0) may declare: far above any the
  // project writes (3V rows of an empty basis), far below a loop that would hang.
  static constexpr uint64_t kMaxEmptyMatrixDimension = uint64_t{1} << 24;

  // `bytes` must outlive the reader.
  explicit BinaryReader(const std::string& bytes) : bytes_(bytes) {}
  BinaryReader(std::string&&) = delete;  // A temporary would dangle.

  Status ReadU32(const char* field, uint32_t* value);
  Status ReadU64(const char* field, uint64_t* value);
  Status ReadF64(const char* field, double* value);
  Status ReadString(const char* field, std::string* value);
  Status ReadMatrix(const char* field, Eigen::MatrixXd* m);
  Status ReadIntMatrix(const char* field, Eigen::MatrixXi* m);

  size_t remaining() const { return bytes_.size() - offset_; }

 private:
  Status ReadRaw(const char* field, void* data, size_t size);
  Status ReadShape(const char* field, size_t element_size, uint64_t* rows, uint64_t* cols);
  const std::string& bytes_;
  size_t offset_ = 0;
};

// FNV-1a 64-bit hash: detects corruption and truncation of a file's payload.
uint64_t Fnv1a64(const char* data, size_t size);

// The frame of deformplan's binary files (body files, checkpoints): a 16-byte magic string,
// the u32 format version, the u64 payload size and the payload's Fnv1a64, then the payload.
struct BinaryFileFormat {
  const char* magic;             // 15 characters and the terminating NUL: "DEFORMPLAN-BODY".
  uint32_t version;              // The one this build writes and reads.
  const char* kind;              // For messages: "body file", "checkpoint".
  const char* stale_hint = "";   // Appended to a version mismatch: "; re-run ...".
};
std::string FrameBinaryFile(const BinaryFileFormat& format, const std::string& payload);
// The payload of a framed file's `bytes`, or an error naming `name` and what is wrong: the
// magic, the version, the size (truncated or extended) or the checksum (corrupt).
StatusOr<std::string> UnframeBinaryFile(const BinaryFileFormat& format, const std::string& bytes,
                                        const std::string& name);

// Reads a whole regular file of at most `max_bytes`; the error names the file and says why
// (missing, a directory or device such as /dev/zero, too large). The size is checked before
// reading, so a hostile path cannot make a reader allocate or wait without bound.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{4} << 30;  // 4 GiB.
StatusOr<std::string> ReadWholeFile(const std::string& path,
                                    std::uintmax_t max_bytes = kMaxInputFileBytes);

// Fnv1a64 of a whole file's bytes (read through ReadWholeFile): which mesh a body came from.
StatusOr<uint64_t> FileChecksum(const std::string& path);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BASE_BINARY_IO_H_
