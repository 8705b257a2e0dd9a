#include "tools/render/image.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace concord::render {

Image side_by_side(const std::vector<Image>& images, int gap) {
  int width = 0, height = 0;
  for (const Image& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  if (!images.empty()) width += gap * static_cast<int>(images.size() - 1);
  Image out(width, height, 255);
  int x0 = 0;
  for (const Image& im : images) {
    for (int y = 0; y < im.height; ++y)
      std::memcpy(out.row(y) + 3 * x0, im.row(y), static_cast<std::size_t>(3) * im.width);
    x0 += im.width + gap;
  }
  return out;
}

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xFF));
}

// One PNG chunk: length, type, data, CRC over type and data.
void put_chunk(std::string& out, const char type[4], const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  const auto* bytes = reinterpret_cast<const Bytef*>(out.data() + start);
  put_u32(out, static_cast<std::uint32_t>(crc32(0L, bytes, static_cast<uInt>(out.size() - start))));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

// Appends the row filtered with each of the five PNG filters (None, Sub, Up, Average, Paeth) and
// keeps the one with the least sum of absolute (signed) values, the usual heuristic.
void put_filtered_row(std::vector<unsigned char>& out, const unsigned char* row,
                      const unsigned char* above, std::size_t n) {
  std::vector<unsigned char> best, candidate(n + 1);
  long best_score = -1;
  for (int filter = 0; filter < 5; ++filter) {
    candidate[0] = static_cast<unsigned char>(filter);
    long score = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const int a = i >= 3 ? row[i - 3] : 0, b = above ? above[i] : 0;
      const int c = i >= 3 && above ? above[i - 3] : 0;
      int predicted = 0;
      switch (filter) {
        case 1:
          predicted = a;
          break;
        case 2:
          predicted = b;
          break;
        case 3:
          predicted = (a + b) / 2;
          break;
        case 4:
          predicted = paeth(a, b, c);
          break;
        default:
          break;
      }
      const auto value = static_cast<unsigned char>(row[i] - predicted);
      candidate[i + 1] = value;
      score += value < 128 ? value : 256 - value;
    }
    if (best_score < 0 || score < best_score) {
      best_score = score;
      best = candidate;
    }
  }
  out.insert(out.end(), best.begin(), best.end());
}

}  // namespace

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(3) * image.width * image.height)
    throw std::runtime_error(path + ": cannot write an empty or malformed image");
  const std::size_t stride = static_cast<std::size_t>(3) * image.width;
  std::vector<unsigned char> raw;
  raw.reserve((stride + 1) * image.height);
  for (int y = 0; y < image.height; ++y)
    put_filtered_row(raw, image.row(y), y > 0 ? image.row(y - 1) : nullptr, stride);
  uLongf deflated_size = compressBound(static_cast<uLong>(raw.size()));
  std::string deflated(deflated_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(deflated.data()), &deflated_size, raw.data(),
                static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error(path + ": zlib could not compress the image");
  deflated.resize(deflated_size);

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter 0, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", deflated);
  put_chunk(png, "IEND", "");

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  out.write(png.data(), static_cast<std::streamsize>(png.size()));
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace concord::render
