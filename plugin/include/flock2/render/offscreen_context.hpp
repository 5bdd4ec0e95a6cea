#pragma once
// An off-screen OpenGL 3.3 core context on Mesa's OSMesa (llvmpipe): no display needed.

#include <cstdint>
#include <vector>

namespace flock2 {

/// Owns an OSMesa context and its RGBA colour buffer. The Renderer draws into whatever context
/// is current; this is one way to make one (a caller with a window uses theirs instead).
class OffscreenContext {
 public:
  /// Creates a GL 3.3 core context with a 24-bit depth buffer for a `width` x `height` image
  /// and makes it current. Throws RenderError for a size outside 1..16384 or when Mesa cannot
  /// make the context (the message names libosmesa6).
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread.
  void makeCurrent();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* context_ = nullptr;  // OSMesaContext
  int width_, height_;
  std::vector<std::uint8_t> buffer_;  // RGBA, bottom row first (OSMesa's layout)
};

}  // namespace flock2
