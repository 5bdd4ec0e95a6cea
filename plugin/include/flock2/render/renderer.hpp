#pragma once
// Drawing birds, obstacles, ground and sky with OpenGL 3.3 core into an image.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "flock2/render/camera.hpp"
#include "flock2/render/image.hpp"
#include "flock2/world/triangle_mesh.hpp"

namespace flock2 {

/// How birds are drawn.
enum class BirdLook {
  kMesh,  ///< the starling mesh, lit
  /// The paper's darts (Fig. 7): flat triangles in the wing plane whose darkness follows their
  /// aspect to the camera, so banking birds change how dark they look and waves show.
  kDart,
};

using Colour = Eigen::Vector3f;  ///< linear RGB in [0, 1]

/// Many copies of one mesh: birds or predators. Spans are read during render() only.
struct InstanceGroup {
  int mesh = -1;  ///< Renderer::upload() id (kDart: ignored)
  BirdLook look = BirdLook::kMesh;
  float scale = 1.0f;                  ///< drawn size / mesh size
  std::span<const Vec3> positions;     ///< [m]
  std::span<const Quat> orientations;  ///< body -> world
  std::span<const Colour> colours;     ///< one per instance, or one for all
};

/// One static mesh placed in the world.
struct MeshPlacement {
  int mesh = -1;                                        ///< Renderer::upload() id
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();  ///< mesh -> world
  Colour colour{0.55f, 0.55f, 0.52f};
};

/// Everything one image shows.
struct RenderFrame {
  Camera camera;
  std::vector<InstanceGroup> groups;
  std::vector<MeshPlacement> statics;
  bool ground = true;              ///< a checkered ground plane
  double ground_height = 0.0;      ///< [m]
  double ground_half_size = 2000;  ///< it reaches this far from the camera in x and z [m]
  Colour sky_zenith{0.32f, 0.52f, 0.80f};
  Colour sky_horizon{0.80f, 0.86f, 0.92f};
  Colour ground_colour{0.42f, 0.50f, 0.34f};
  double fog_distance = 1500;  ///< e-folding distance of the haze toward the horizon [m]
};

/// Draws RenderFrames into images with whatever OpenGL 3.3 core context is current when it is
/// constructed (OffscreenContext, or a caller's own); every call must be made with that context
/// current. Not thread-safe. The image is rendered with `samples`-fold multisampling into a
/// framebuffer of its own and read back, so the context's default framebuffer size is unused.
class Renderer {
 public:
  /// Throws RenderError for an impossible size or a context without GL 3.3.
  Renderer(int width, int height, int samples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads a mesh (flat-shaded: one normal per triangle) and returns its id.
  int upload(const TriangleMesh& mesh);
  /// Renders `frame`; the returned image has the renderer's size.
  Image render(const RenderFrame& frame);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Gpu;
  std::unique_ptr<Gpu> gpu_;
  int width_, height_;
};

/// A colour ramp (dark blue -> cyan -> yellow -> red) at t in [0, 1] (clamped).
Colour rampColour(double t);

/// A diverging ramp for a signed quantity at t in [0, 1] (clamped): blue at 0, a light grey at
/// 0.5, red at 1.
Colour divergingColour(double t);

/// Writes `text` (digits, letters, '/', '^', '.', '-', '+', ':', ' ') into `image` with its
/// top-left corner at pixel (x, y), `scale` pixels per font pixel (a 3x5 font).
void drawLabel(Image& image, int x, int y, const std::string& text, int scale,
               const Colour& colour);

/// Draws a vertical legend of `ramp` (rampColour or divergingColour) into the right edge of
/// `image`, labelled with `lo` and `hi` and a short unit text (digits, letters a-z, '/', '^',
/// '.', '-', '+', ' ').
void drawRampLegend(Image& image, double lo, double hi, const char* unit,
                    Colour (*ramp)(double) = rampColour);

}  // namespace flock2
