#include "autotelic/io/frames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "autotelic/io/atomic_file.hpp"

namespace autotelic::io {
namespace {

// stb hands the PNG's bytes to this callback, which appends them to the AtomicFile.
void append_to(void* context, void* data, int size) {
  static_cast<AtomicFile*>(context)->append(std::string_view(static_cast<const char*>(data), size));
}

}  // namespace

std::string write_png(const std::string& path, const core::Image& img, int scale) {
  const int w = img.width * scale, h = img.height * scale;
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float v = std::clamp(img.at(x / scale, y / scale), 0.0f, 1.0f);
      px[static_cast<std::size_t>(y) * w + x] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
  }
  AtomicFile file(path);
  if (stbi_write_png_to_func(append_to, &file, w, h, 1, px.data(), w) == 0) return "cannot write " + path;
  return file.commit(false);
}

std::string write_frames(const std::string& dir, const std::vector<core::Image>& frames, long long from,
                         long long upto) {
  if (upto <= from) return "";
  const std::filesystem::path folder = std::filesystem::path(dir) / "frames";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return "cannot create " + folder.string() + ": " + ec.message();
  for (long long i = from; i < upto; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "step-%06lld.png", i + 1);
    if (std::string e = write_png((folder / name).string(), frames[i], kFrameScale); !e.empty()) return e;
  }
  return sync_folder(folder.string());
}

}  // namespace autotelic::io
