#include "flock2/render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace flock2 {
namespace {

// Vertex shader of every mesh: per-instance position, orientation (quaternion) and colour; a
// static mesh is one instance with constant attributes and its model matrix.
const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 i_pos;
layout(location = 3) in vec4 i_rot;
layout(location = 4) in vec3 i_colour;
uniform mat4 u_viewproj;
uniform mat4 u_model;
uniform float u_scale;
out vec3 v_normal;
out vec3 v_world;
out vec3 v_colour;
vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
void main() {
  vec3 local = (u_model * vec4(a_pos, 1.0)).xyz * u_scale;
  vec3 p = i_pos + rotate(i_rot, local);
  v_normal = rotate(i_rot, mat3(u_model) * a_normal);
  v_world = p;
  v_colour = i_colour;
  gl_Position = u_viewproj * vec4(p, 1.0);
}
)";

// Fragment shader: mode 0 lit (two-sided Lambert), 1 dart (darker the more it faces the eye),
// 2 ground (lit, checkered every 10 m); then haze toward the horizon colour with distance.
const char* kMeshFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
in vec3 v_colour;
uniform vec3 u_eye;
uniform vec3 u_sun;
uniform vec3 u_horizon;
uniform float u_fog;
uniform int u_mode;
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  vec3 c;
  if (u_mode == 1) {
    c = mix(vec3(0.86), v_colour, 0.2 + 0.8 * abs(dot(n, v)));
  } else {
    if (dot(n, v) < 0.0) n = -n;
    c = v_colour * (0.35 + 0.65 * max(dot(n, u_sun), 0.0));
    if (u_mode == 2) c *= 0.92 + 0.08 * mod(floor(v_world.x / 10.0) + floor(v_world.z / 10.0), 2.0);
  }
  float haze = 1.0 - exp(-length(u_eye - v_world) / u_fog);
  o_colour = vec4(mix(c, u_horizon, haze), 1.0);
}
)";

// Sky: a full-screen triangle, coloured by the height of the view ray.
const char* kSkyVertex = R"(#version 330 core
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  gl_Position = vec4(p, 1.0, 1.0);
}
)";
const char* kSkyFragment = R"(#version 330 core
uniform mat4 u_inverse_viewproj;
uniform vec2 u_size;
uniform vec3 u_eye;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
out vec4 o_colour;
void main() {
  vec2 ndc = 2.0 * gl_FragCoord.xy / u_size - 1.0;
  vec4 far = u_inverse_viewproj * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - u_eye);
  o_colour = vec4(mix(u_horizon, u_zenith, sqrt(clamp(dir.y * 2.0, 0.0, 1.0))), 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(std::string("shader compilation failed: ") + log);
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vertex), f = compile(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw RenderError("shader program did not link");
  return p;
}

Eigen::Matrix4f toFloat(const Eigen::Matrix4d& m) {
  return m.cast<float>();
}

}  // namespace

struct Renderer::Gpu {
  GLuint mesh_program = 0, sky_program = 0, empty_vao = 0, instance_buffer = 0;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0, resolve_fbo = 0, resolve_rb = 0;
  struct Mesh {
    GLuint vao = 0, vbo = 0;
    GLsizei vertices = 0;
  };
  std::vector<Mesh> meshes;
  int dart = -1, ground = -1;
  std::vector<float> instance_data;
  std::vector<std::uint8_t> pixels;

  GLint loc(GLuint program, const char* name) const { return glGetUniformLocation(program, name); }
};

Renderer::Renderer(int width, int height, int samples)
    : gpu_(std::make_unique<Gpu>()), width_(width), height_(height) {
  checkImageSize(width, height);
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  int major = 0, minor = 0;
  if (!version || std::sscanf(version, "%d.%d", &major, &minor) != 2 || major * 10 + minor < 33) {
    throw RenderError(std::string("the current OpenGL context is ") + (version ? version : "none") +
                      "; the renderer needs OpenGL 3.3 core");
  }
  Gpu& g = *gpu_;
  g.mesh_program = link(kMeshVertex, kMeshFragment);
  g.sky_program = link(kSkyVertex, kSkyFragment);
  glGenVertexArrays(1, &g.empty_vao);
  glGenBuffers(1, &g.instance_buffer);
  // The multisampled framebuffer and the one it resolves into for reading.
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 0, int(max_samples));
  glGenFramebuffers(1, &g.fbo);
  glGenRenderbuffers(1, &g.colour_rb);
  glGenRenderbuffers(1, &g.depth_rb);
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, g.colour_rb);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.colour_rb);
  glBindRenderbuffer(GL_RENDERBUFFER, g.depth_rb);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.depth_rb);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("the multisampled framebuffer is incomplete (" + std::to_string(width) + "x" +
                      std::to_string(height) + ", " + std::to_string(samples) + " samples)");
  }
  glGenFramebuffers(1, &g.resolve_fbo);
  glGenRenderbuffers(1, &g.resolve_rb);
  glBindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, g.resolve_rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.resolve_rb);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError("the read-back framebuffer is incomplete");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  g.pixels.resize(std::size_t(width) * height * 4);

  // The paper's dart: a flat triangle in the wing plane, starling-sized (0.2 m by 0.38 m).
  TriangleMesh dart;
  dart.vertices = {0.1f, 0.f, 0.f, -0.1f, 0.f, 0.19f, -0.1f, 0.f, -0.19f};
  dart.indices = {0, 1, 2};
  g.dart = upload(dart);
  TriangleMesh quad;  // the ground: a unit square at y = 0, facing +y
  quad.vertices = {-1.f, 0.f, -1.f, 1.f, 0.f, -1.f, 1.f, 0.f, 1.f, -1.f, 0.f, 1.f};
  quad.indices = {0, 2, 1, 0, 3, 2};
  g.ground = upload(quad);
  if (glGetError() != GL_NO_ERROR) throw RenderError("OpenGL reported an error while setting up");
}

Renderer::~Renderer() {
  Gpu& g = *gpu_;
  for (auto& m : g.meshes) {
    glDeleteBuffers(1, &m.vbo);
    glDeleteVertexArrays(1, &m.vao);
  }
  glDeleteBuffers(1, &g.instance_buffer);
  glDeleteVertexArrays(1, &g.empty_vao);
  glDeleteRenderbuffers(1, &g.colour_rb);
  glDeleteRenderbuffers(1, &g.depth_rb);
  glDeleteRenderbuffers(1, &g.resolve_rb);
  glDeleteFramebuffers(1, &g.fbo);
  glDeleteFramebuffers(1, &g.resolve_fbo);
  glDeleteProgram(g.mesh_program);
  glDeleteProgram(g.sky_program);
}

int Renderer::upload(const TriangleMesh& mesh) {
  // Flat shading: three vertices per triangle, each with the triangle's normal.
  std::vector<float> data;
  data.reserve(mesh.indices.size() * 6);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vec3 a = mesh.vertex(std::size_t(mesh.indices[t])),
               b = mesh.vertex(std::size_t(mesh.indices[t + 1])),
               c = mesh.vertex(std::size_t(mesh.indices[t + 2]));
    Vec3 n = (b - a).cross(c - a);
    n = n.squaredNorm() > 0 ? Vec3(n.normalized()) : Vec3::UnitY();
    for (const Vec3* p : {&a, &b, &c}) {
      data.insert(data.end(), {float(p->x()), float(p->y()), float(p->z()), float(n.x()),
                               float(n.y()), float(n.z())});
    }
  }
  Gpu::Mesh m;
  m.vertices = GLsizei(data.size() / 6);
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  gpu_->meshes.push_back(m);
  return int(gpu_->meshes.size() - 1);
}

Image Renderer::render(const RenderFrame& frame) {
  Gpu& g = *gpu_;
  const Eigen::Matrix4d viewproj =
      frame.camera.projection(double(width_) / height_) * frame.camera.view();
  const Eigen::Matrix4f vp = toFloat(viewproj), inverse = toFloat(viewproj.inverse());
  const Vec3& eye = frame.camera.position;
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  glViewport(0, 0, width_, height_);
  glClearColor(frame.sky_horizon.x(), frame.sky_horizon.y(), frame.sky_horizon.z(), 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_CULL_FACE);

  // Sky first, behind everything.
  glDisable(GL_DEPTH_TEST);
  glUseProgram(g.sky_program);
  glUniformMatrix4fv(g.loc(g.sky_program, "u_inverse_viewproj"), 1, GL_FALSE, inverse.data());
  glUniform2f(g.loc(g.sky_program, "u_size"), float(width_), float(height_));
  glUniform3f(g.loc(g.sky_program, "u_eye"), float(eye.x()), float(eye.y()), float(eye.z()));
  glUniform3fv(g.loc(g.sky_program, "u_zenith"), 1, frame.sky_zenith.data());
  glUniform3fv(g.loc(g.sky_program, "u_horizon"), 1, frame.sky_horizon.data());
  glBindVertexArray(g.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glEnable(GL_DEPTH_TEST);
  glUseProgram(g.mesh_program);
  const GLuint p = g.mesh_program;
  glUniformMatrix4fv(g.loc(p, "u_viewproj"), 1, GL_FALSE, vp.data());
  glUniform3f(g.loc(p, "u_eye"), float(eye.x()), float(eye.y()), float(eye.z()));
  const Eigen::Vector3f sun = Eigen::Vector3f(0.4f, 1.0f, 0.3f).normalized();
  glUniform3fv(g.loc(p, "u_sun"), 1, sun.data());
  glUniform3fv(g.loc(p, "u_horizon"), 1, frame.sky_horizon.data());
  glUniform1f(g.loc(p, "u_fog"), float(frame.fog_distance));
  const GLint u_model = g.loc(p, "u_model"), u_scale = g.loc(p, "u_scale"),
              u_mode = g.loc(p, "u_mode");

  // One static mesh: constant instance attributes, its model matrix.
  auto drawStatic = [&](int mesh, const Eigen::Matrix4d& model, const Colour& colour, int mode) {
    const Gpu::Mesh& m = g.meshes.at(std::size_t(mesh));
    glBindVertexArray(m.vao);
    for (GLuint a = 2; a <= 4; ++a) glDisableVertexAttribArray(a);
    glVertexAttrib3f(2, 0.f, 0.f, 0.f);
    glVertexAttrib4f(3, 0.f, 0.f, 0.f, 1.f);
    glVertexAttrib3f(4, colour.x(), colour.y(), colour.z());
    const Eigen::Matrix4f mf = toFloat(model);
    glUniformMatrix4fv(u_model, 1, GL_FALSE, mf.data());
    glUniform1f(u_scale, 1.f);
    glUniform1i(u_mode, mode);
    glDrawArrays(GL_TRIANGLES, 0, m.vertices);
  };
  if (frame.ground) {
    Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
    model(0, 0) = model(2, 2) = frame.ground_half_size;
    model(0, 3) = eye.x();
    model(1, 3) = frame.ground_height;
    model(2, 3) = eye.z();
    drawStatic(g.ground, model, frame.ground_colour, 2);
  }
  for (const MeshPlacement& s : frame.statics) drawStatic(s.mesh, s.model, s.colour, 0);

  // Instanced groups: position, quaternion (x, y, z, w), colour per instance.
  for (const InstanceGroup& group : frame.groups) {
    const std::size_t n = group.positions.size();
    if (n == 0) continue;
    g.instance_data.resize(n * 10);
    for (std::size_t i = 0; i < n; ++i) {
      float* d = &g.instance_data[i * 10];
      const Vec3& x = group.positions[i];
      const Quat& q = group.orientations[i];
      const Colour& c = group.colours[group.colours.size() == n ? i : 0];
      const float values[10] = {float(x.x()), float(x.y()), float(x.z()), float(q.x()),
                                float(q.y()), float(q.z()), float(q.w()), c.x(),
                                c.y(),        c.z()};
      std::memcpy(d, values, sizeof values);
    }
    const int mesh = group.look == BirdLook::kDart ? g.dart : group.mesh;
    const Gpu::Mesh& m = g.meshes.at(std::size_t(mesh));
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.instance_buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.instance_data.size() * sizeof(float)),
                 g.instance_data.data(), GL_STREAM_DRAW);
    const GLsizei stride = 10 * sizeof(float);
    const GLint sizes[3] = {3, 4, 3};
    std::size_t offset = 0;
    for (GLuint a = 2; a <= 4; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, sizes[a - 2], GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(offset * sizeof(float)));
      glVertexAttribDivisor(a, 1);
      offset += std::size_t(sizes[a - 2]);
    }
    const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
    glUniformMatrix4fv(u_model, 1, GL_FALSE, identity.data());
    glUniform1f(u_scale, group.scale);
    glUniform1i(u_mode, group.look == BirdLook::kDart ? 1 : 0);
    glDrawArraysInstanced(GL_TRIANGLES, 0, m.vertices, GLsizei(n));
    for (GLuint a = 2; a <= 4; ++a) {
      glVertexAttribDivisor(a, 0);
      glDisableVertexAttribArray(a);
    }
  }
  glBindVertexArray(0);

  // Resolve the samples and read back, top row first.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.resolve_fbo);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.resolve_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, g.pixels.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    throw RenderError("OpenGL error " + std::to_string(e) + " while rendering");
  }
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgb.resize(std::size_t(width_) * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = &g.pixels[std::size_t(height_ - 1 - y) * width_ * 4];
    std::uint8_t* dst = &image.rgb[std::size_t(y) * width_ * 3];
    for (int x = 0; x < width_; ++x) {
      dst[3 * x] = src[4 * x], dst[3 * x + 1] = src[4 * x + 1], dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return image;
}

Colour rampColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Piecewise linear through dark blue, cyan, yellow, red.
  const Colour stops[4] = {
      {0.10f, 0.15f, 0.55f}, {0.10f, 0.80f, 0.90f}, {0.98f, 0.90f, 0.15f}, {0.85f, 0.10f, 0.10f}};
  const double s = t * 3.0;
  const int k = std::min(2, int(s));
  const float f = float(s - k);
  return stops[k] * (1.f - f) + stops[k + 1] * f;
}

Colour divergingColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Piecewise linear through blue, a light grey, red.
  const Colour stops[3] = {{0.10f, 0.25f, 0.85f}, {0.85f, 0.85f, 0.85f}, {0.85f, 0.10f, 0.10f}};
  const double s = t * 2.0;
  const int k = std::min(1, int(s));
  const float f = float(s - k);
  return stops[k] * (1.f - f) + stops[k + 1] * f;
}

namespace {

// A 3x5 pixel font: each glyph is five rows of three bits, most significant bit on the left.
const unsigned char* glyph(char c) {
  static const unsigned char digits[10][5] = {
      {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
      {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}};
  static const unsigned char letters[26][5] = {
      {2, 5, 7, 5, 5}, {6, 5, 6, 5, 6}, {3, 4, 4, 4, 3}, {6, 5, 5, 5, 6}, {7, 4, 6, 4, 7},
      {7, 4, 6, 4, 4}, {3, 4, 5, 5, 3}, {5, 5, 7, 5, 5}, {7, 2, 2, 2, 7}, {1, 1, 1, 5, 2},
      {5, 5, 6, 5, 5}, {4, 4, 4, 4, 7}, {5, 7, 7, 5, 5}, {6, 5, 5, 5, 5}, {2, 5, 5, 5, 2},
      {6, 5, 6, 4, 4}, {2, 5, 5, 6, 3}, {6, 5, 6, 5, 5}, {3, 4, 2, 1, 6}, {7, 2, 2, 2, 2},
      {5, 5, 5, 5, 7}, {5, 5, 5, 5, 2}, {5, 5, 7, 7, 5}, {5, 5, 2, 5, 5}, {5, 5, 2, 2, 2},
      {7, 1, 2, 4, 7}};
  static const unsigned char dot[5] = {0, 0, 0, 0, 2}, minus[5] = {0, 0, 7, 0, 0},
                             plus[5] = {0, 2, 7, 2, 0}, slash[5] = {1, 1, 2, 4, 4},
                             caret[5] = {2, 5, 0, 0, 0}, colon[5] = {0, 2, 0, 2, 0},
                             blank[5] = {0, 0, 0, 0, 0};
  if (c >= '0' && c <= '9') return digits[c - '0'];
  if (c >= 'a' && c <= 'z') return letters[c - 'a'];
  if (c >= 'A' && c <= 'Z') return letters[c - 'A'];
  switch (c) {
    case '.':
      return dot;
    case '-':
      return minus;
    case '+':
      return plus;
    case '/':
      return slash;
    case '^':
      return caret;
    case ':':
      return colon;
    default:
      return blank;
  }
}

void put(Image& image, int x, int y, const Colour& c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = &image.rgb[(std::size_t(y) * image.width + x) * 3];
  for (int k = 0; k < 3; ++k) p[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.f, 1.f) * 255));
}

}  // namespace

void drawLabel(Image& image, int x, int y, const std::string& s, int scale, const Colour& c) {
  for (char ch : s) {
    const unsigned char* rows = glyph(ch);
    for (int r = 0; r < 5; ++r) {
      for (int col = 0; col < 3; ++col) {
        if (!(rows[r] & (4 >> col))) continue;
        for (int dy = 0; dy < scale; ++dy) {
          for (int dx = 0; dx < scale; ++dx)
            put(image, x + col * scale + dx, y + r * scale + dy, c);
        }
      }
    }
    x += 4 * scale;
  }
}

void drawRampLegend(Image& image, double lo, double hi, const char* unit, Colour (*ramp)(double)) {
  const int scale = std::max(1, image.height / 360);
  const int bar_w = 6 * scale, bar_h = image.height / 3;
  const int x0 = image.width - bar_w - 30 * scale, y0 = image.height / 3;
  const Colour ink{0.1f, 0.1f, 0.1f};
  for (int y = 0; y < bar_h; ++y) {
    const Colour c = ramp(1.0 - double(y) / (bar_h - 1));
    for (int x = 0; x < bar_w; ++x) put(image, x0 + x, y0 + y, c);
  }
  char label[32];
  std::snprintf(label, sizeof label, "%.3g", hi);
  drawLabel(image, x0 + bar_w + 2 * scale, y0, label, scale, ink);
  std::snprintf(label, sizeof label, "%.3g", lo);
  drawLabel(image, x0 + bar_w + 2 * scale, y0 + bar_h - 5 * scale, label, scale, ink);
  drawLabel(image, x0 - 2 * scale, y0 - 8 * scale, unit, scale, ink);
}

}  // namespace flock2
