#pragma once
// A gray image: the paper's 40 x 10 camera image S, prediction P and error map E all use it.

#include <span>
#include <vector>

namespace autotelic::core {

/// A row-major grid of floats, sized once when made. Index (col, row), col along the width.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> data;  ///< width * height values, row-major

  Image() = default;
  Image(int w, int h) : width(w), height(h), data(static_cast<std::size_t>(w) * h, 0.0f) {}

  float& at(int col, int row) { return data[static_cast<std::size_t>(row) * width + col]; }
  float at(int col, int row) const { return data[static_cast<std::size_t>(row) * width + col]; }
  std::span<float> view() { return data; }
  std::span<const float> view() const { return data; }
  int size() const { return width * height; }
};

/// Sets every value to `v` without reallocating.
void fill(Image& img, float v);

}  // namespace autotelic::core
