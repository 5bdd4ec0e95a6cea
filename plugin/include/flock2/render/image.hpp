#pragma once
// An RGB image in memory and its PNG file (libpng).

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace flock2 {

/// A rendering problem a caller can fix: an impossible size, a context that cannot be made, a
/// file that cannot be written. The message names the value or file.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Largest image edge the renderer and the off-screen context accept [pixels] (OSMesa's own
/// limit is 16384).
constexpr int kMaxImageEdge = 16384;

/// Throws RenderError naming the size unless both sides are 1..kMaxImageEdge pixels.
void checkImageSize(int width, int height);

/// 8-bit RGB pixels, row 0 at the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes

  /// The pixel at column x, row y (0, 0 = top left) as {r, g, b}.
  const std::uint8_t* at(int x, int y) const { return &rgb[(std::size_t(y) * width + x) * 3]; }
};

/// Writes `image` as an 8-bit RGB PNG through a temporary name (whole or absent). Throws
/// RenderError naming the file when it cannot be written.
void writePng(const std::filesystem::path& path, const Image& image);

/// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws RenderError naming the file.
Image readPng(const std::filesystem::path& path);

}  // namespace flock2
