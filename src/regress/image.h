#pragma once
// The raster that regression checks compare: the renderer's RGBA8 image (figure/image.h).

#include <string>

#include "figure/image.h"

namespace gyrophase::regress {

using figure::Image;

// Throws InputError naming `what` unless width, height >= 1 and rgba holds 4·width·height bytes.
void ValidateImage(const Image& image, const std::string& what);

}  // namespace gyrophase::regress
