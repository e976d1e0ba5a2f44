// How the image metrics name an image in their messages (internal to tyndall_image).
#pragma once

#include <string>

#include "tyndall/image/image.h"

namespace tyndall::image {

// "<width>x<height>x<channels>", e.g. "320x180x3".
inline std::string sizeText(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
           std::to_string(image.channels);
}

} // namespace tyndall::image
