// PNG output of packed RGB images through lodepng.
#pragma once

#include <string>

namespace rcmsim::render {

/// Writes a packed 8-bit RGB image of width x height pixels to a PNG file. When bottom_up is
/// true the first row in rgb is the bottom of the image (OpenGL read-back order). Throws
/// RenderError naming the file when encoding or writing fails.
void writePngRgb(const std::string& png_path, const unsigned char* rgb, int width, int height,
                 bool bottom_up = true);

}  // namespace rcmsim::render
