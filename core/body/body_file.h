// The versioned binary body file written by deformplan_precompute.
//
// Layout: magic "DEFORMPLAN-BODY\0" (16 bytes), format version (u32), payload size (u64),
// FNV-1a 64 of the payload (u64), payload. Loading checks all four before parsing, so a
// wrong, truncated, corrupt or old-version file is an error naming the file and the reason.
#ifndef DEFORMPLAN_CORE_BODY_BODY_FILE_H_
#define DEFORMPLAN_CORE_BODY_BODY_FILE_H_

#include <string>

#include "core/base/binary_io.h"
#include "core/body/body.h"
#include "core/base/status.h"

namespace deformplan {

// 2: the source mesh's checksum after its path.
inline constexpr uint32_t kBodyFileVersion = 2;

// The file's frame (magic, version, kind); the fuzz target frames arbitrary payloads with it.
BinaryFileFormat BodyFileFormat();

// Writes atomically: on failure nothing is left at `path`.
Status SaveBody(const Body& body, const std::string& path);
StatusOr<Body> LoadBody(const std::string& path);

// The same in memory (the file's bytes), for tests.
std::string SerializeBody(const Body& body);
StatusOr<Body> DeserializeBody(const std::string& bytes, const std::string& name_for_errors);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_BODY_BODY_FILE_H_
