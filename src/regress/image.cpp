#include "regress/image.h"

#include <algorithm>
#include <string>

#include "model/error.h"

namespace gyrophase::regress {

void ValidateImage(const figure::Image& image, const std::string& what) {
  const std::size_t expected =
      4 * static_cast<std::size_t>(std::max(image.width, 0)) * std::max(image.height, 0);
  if (image.width < 1 || image.height < 1 || image.rgba.size() != expected)
    throw InputError(what + ": an image of " + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + " px with " +
                     std::to_string(image.rgba.size()) +
                     " bytes of RGBA; allowed: width, height >= 1 and 4 bytes per pixel");
}

}  // namespace gyrophase::regress
