#include "core/world/embree_device.h"

#include <glog/logging.h>

namespace deformplan {
namespace {

const char* ErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "none";
    case RTC_ERROR_UNKNOWN: return "unknown";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    default: LOG(FATAL) << "unhandled RTCError " << static_cast<int>(code);
  }
  return "";
}

}  // namespace

EmbreeDevice::EmbreeDevice() : device_(rtcNewDevice(nullptr)) {
  // rtcNewDevice reports its own failure through rtcGetDeviceError(nullptr) only.
  CHECK(device_ != nullptr) << "rtcNewDevice failed: Embree error "
                            << ErrorName(rtcGetDeviceError(nullptr));
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::OnError, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

EmbreeScenePtr EmbreeDevice::NewScene() const {
  RTCScene scene = rtcNewScene(device_);
  CHECK(scene != nullptr) << "rtcNewScene failed: " << FirstError().message();
  return EmbreeScenePtr(scene);
}

EmbreeGeometryPtr EmbreeDevice::NewGeometry(RTCGeometryType type) const {
  RTCGeometry geometry = rtcNewGeometry(device_, type);
  CHECK(geometry != nullptr) << "rtcNewGeometry failed: " << FirstError().message();
  return EmbreeGeometryPtr(geometry);
}

Status EmbreeDevice::FirstError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (first_error_.empty()) return Status::Ok();
  return Status::Error(first_error_);
}

void EmbreeDevice::OnError(void* user, RTCError code, const char* message) {
  auto* self = static_cast<EmbreeDevice*>(user);
  const std::string text = std::string("Embree error (") + ErrorName(code) + "): " +
                           (message != nullptr ? message : "");
  LOG(ERROR) << text;
  std::lock_guard<std::mutex> lock(self->mutex_);
  if (self->first_error_.empty()) self->first_error_ = text;
}

}  // namespace deformplan
