#pragma once
// An RGB image in memory, the strip of several side by side, and its PNG file (written with
// zlib's deflate and CRC: no image library).

#include <string>
#include <vector>

namespace concord::render {

/// 8-bit RGB, rows from top to bottom, 3 * width bytes per row.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  ///< 3 * width * height bytes

  Image() = default;
  Image(int w, int h, unsigned char fill = 0)
      : width(w), height(h), rgb(static_cast<std::size_t>(3) * w * h, fill) {}
  unsigned char* row(int y) { return rgb.data() + static_cast<std::size_t>(3) * width * y; }
  const unsigned char* row(int y) const {
    return rgb.data() + static_cast<std::size_t>(3) * width * y;
  }
};

/// The images side by side, left to right, `gap` white pixels between two, on a canvas as high as
/// the highest (shorter ones top-aligned, the rest white).
Image side_by_side(const std::vector<Image>& images, int gap);

/// Writes the image as an 8-bit RGB PNG (each row filtered with the PNG filter of the least sum of
/// absolute values, deflated at level 6). Throws std::runtime_error naming the file when it cannot
/// be written, or for an empty image.
void write_png(const std::string& path, const Image& image);

}  // namespace concord::render
