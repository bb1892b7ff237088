#include "autotelic/core/image.hpp"

#include <algorithm>

namespace autotelic::core {

void fill(Image& img, float v) { std::fill(img.data.begin(), img.data.end(), v); }

}  // namespace autotelic::core
