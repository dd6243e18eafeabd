// PNG encoding and decoding of RGB images (libpng), in memory, so that files are written with
// the atomic writer of core/base.
#ifndef DEFORMPLAN_CORE_RENDER_PNG_H_
#define DEFORMPLAN_CORE_RENDER_PNG_H_

#include <string>

#include "core/base/status.h"
#include "core/render/rgb_image.h"

namespace deformplan {

// The PNG bytes of `image`. `compression` is zlib's level, 0 (none) … 9 (smallest); level 1
// keeps encoding a 640×480 frame to a few milliseconds. Fails with libpng's message.
StatusOr<std::string> EncodePng(const RgbImage& image, int compression = 1);

// The RGB image of PNG bytes (any bit depth or colour type, converted to 8-bit RGB, alpha
// dropped). `source` names the data in messages.
StatusOr<RgbImage> DecodePng(const std::string& bytes, const std::string& source);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_RENDER_PNG_H_
