// Fuzzes the mesh front end (core/mesh/mesh_import.h: assimp in its child process, the reply,
// welding, unit and validity checks) on arbitrary bytes saved as an .obj file: it must return
// a Status, never crash. The child process isolates assimp itself, so what this covers is the
// project's side of the import.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "core/mesh/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      "/tmp/deformplan_mesh_fuzzer_" + std::to_string(getpid()) + ".obj";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data),
                                              static_cast<std::streamsize>(size));
  (void)deformplan::ImportSurfaceMesh(path);
  unlink(path.c_str());
  return 0;
}
