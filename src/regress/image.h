#pragma once
// Checks on the raster that regression checks compare (figure::Image, figure/image.h).

#include <string>

#include "figure/image.h"

namespace gyrophase::regress {

// Throws InputError naming `what` unless width, height >= 1 and rgba holds 4·width·height bytes.
void ValidateImage(const figure::Image& image, const std::string& what);

}  // namespace gyrophase::regress
