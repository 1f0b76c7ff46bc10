#include "rcmsim/render/png_writer.hpp"

#include <lodepng.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render {

void writePngRgb(const std::string& png_path, const unsigned char* rgb, int width, int height,
                 bool bottom_up) {
  if (rgb == nullptr || width <= 0 || height <= 0) {
    throw RenderError(png_path + ": cannot write an empty image");
  }
  // lodepng wants the top row first
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  std::vector<unsigned char> top_down(row * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const int src_y = bottom_up ? height - 1 - y : y;
    std::memcpy(top_down.data() + row * y, rgb + row * src_y, row);
  }
  std::vector<unsigned char> png;
  const unsigned error = lodepng::encode(png, top_down, static_cast<unsigned>(width),
                                         static_cast<unsigned>(height), LCT_RGB, 8);
  if (error != 0) {
    throw RenderError(png_path + ": PNG encoding failed: " + lodepng_error_text(error));
  }
  // under a temporary name, renamed into place (docs/outputs.md's rule)
  const std::string tmp = png_path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw RenderError(png_path + ": cannot open " + tmp + " for writing");
  const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  if (std::fclose(f) != 0 || !ok || std::rename(tmp.c_str(), png_path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw RenderError(png_path + ": PNG write failed");
  }
}

}  // namespace rcmsim::render
