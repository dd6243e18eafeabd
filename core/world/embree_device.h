// RAII ownership of Embree 3 handles: a device with its error callback, scenes and geometries.
#ifndef DEFORMPLAN_CORE_WORLD_EMBREE_DEVICE_H_
#define DEFORMPLAN_CORE_WORLD_EMBREE_DEVICE_H_

#include <memory>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

#include "core/base/status.h"

namespace deformplan {

struct EmbreeSceneDeleter {
  void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
};
struct EmbreeGeometryDeleter {
  void operator()(RTCGeometry geometry) const { rtcReleaseGeometry(geometry); }
};

// Sole owners of one reference to an Embree scene or geometry (released on destruction).
using EmbreeScenePtr = std::unique_ptr<RTCSceneTy, EmbreeSceneDeleter>;
using EmbreeGeometryPtr = std::unique_ptr<RTCGeometryTy, EmbreeGeometryDeleter>;

// One Embree device and its error callback. Scenes and geometries made here must be destroyed
// before the device; owners therefore declare the device member first. Not copyable or
// movable: Embree holds a pointer to this object as the callback's user data.
class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }

  // A new empty scene (CHECK-fails if Embree cannot make one).
  EmbreeScenePtr NewScene() const;
  // A new geometry of `type` (CHECK-fails if Embree cannot make one).
  EmbreeGeometryPtr NewGeometry(RTCGeometryType type) const;

  // Ok, or the first error Embree reported on this device (e.g. out of memory at a commit).
  Status FirstError() const;

 private:
  static void OnError(void* user, RTCError code, const char* message);

  RTCDevice device_ = nullptr;
  mutable std::mutex mutex_;  // Guards first_error_: Embree may call back from any thread.
  std::string first_error_;
};

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_WORLD_EMBREE_DEVICE_H_
