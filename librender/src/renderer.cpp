#include "icerender/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <map>

namespace ice::render {

namespace {

std::string last_version;

const char* body_vs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;   // body frame
layout(location = 1) in int a_body;
layout(location = 2) in vec3 a_edge;  // barycentric; 1 on all three corners for a fan diagonal
uniform samplerBuffer u_bodies;       // per body: position, quaternion (w, x, y, z), colour
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_edge;
flat out vec3 v_colour;
vec3 rotate(vec4 q, vec3 v) {
  vec3 u = q.yzw;
  return v + 2.0 * cross(u, cross(u, v) + q.x * v);
}
void main() {
  vec4 p = texelFetch(u_bodies, 3 * a_body);
  vec4 q = texelFetch(u_bodies, 3 * a_body + 1);
  v_colour = texelFetch(u_bodies, 3 * a_body + 2).rgb;
  v_world = p.xyz + rotate(q, a_pos);
  v_edge = a_edge;
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}
)";

const char* body_fs = R"(#version 330 core
in vec3 v_world;
in vec3 v_edge;
flat in vec3 v_colour;
uniform vec3 u_eye;
uniform float u_edge_darkness;  // 0: no edges
uniform float u_edge_width;     // [px]
out vec4 o_colour;
void main() {
  // Flat shading: the face normal from the screen-space derivatives of the
  // world position (exact within a triangle), turned towards the eye.
  vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;
  vec3 sun = normalize(vec3(0.35, -0.55, 0.76));
  float light = 0.36 + 0.50 * max(dot(n, sun), 0.0) + 0.22 * max(dot(n, v), 0.0);
  vec3 c = min(v_colour * light, vec3(1.0));
  // Polygon edges, about u_edge_width px wide and anti-aliased, from the
  // distance to the nearest real edge in pixels; faded out on faces only a
  // few edge widths across, so a far view of many small elements does not
  // turn dark.
  vec3 w = fwidth(v_edge);
  vec3 px = v_edge / max(w, vec3(1e-6));
  float d = min(px.x, min(px.y, px.z));
  float size = 1.0 / max(max(w.x, w.y), w.z);  // smallest triangle height [px], roughly
  float ew = u_edge_width;
  float edge = (1.0 - smoothstep(0.4 * ew, 1.4 * ew, d)) * smoothstep(3.0 * ew, 12.0 * ew, size) * u_edge_darkness;
  o_colour = vec4(c * (1.0 - edge), 1.0);
}
)";

const char* water_vs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * vec4(a_pos, 1.0); }
)";

const char* water_fs = R"(#version 330 core
uniform vec4 u_colour;
out vec4 o_colour;
void main() { o_colour = u_colour; }
)";

GLuint compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(std::string("icerender shader does not compile: ") + log);
  }
  return s;
}

GLuint link(const char* vs, const char* fs) {
  GLuint p = glCreateProgram();
  GLuint a = compile(GL_VERTEX_SHADER, vs), b = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, a);
  glAttachShader(p, b);
  glLinkProgram(p);
  glDeleteShader(a);
  glDeleteShader(b);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw Error(std::string("icerender shaders do not link: ") + log);
  }
  return p;
}

Eigen::Matrix4f to_float(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace

struct Renderer::Impl {
  int width = 0, height = 0, samples = 1;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer, bottom row first
  GLuint vao = 0, vbo = 0, body_tbo_buf = 0, body_tex = 0;
  GLuint water_vao = 0, water_vbo = 0;
  GLuint body_prog = 0, water_prog = 0;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0;
  GLsizei vertex_count = 0;
  int bodies = 0;
  bool water = true;
  double water_z = 0.0;
  std::vector<float> body_data;

  void make_current() {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw Error("OSMesa: cannot make the context current");
  }
};

Renderer::Renderer(const SceneModel& scene, int width, int height, int samples) : impl_(new Impl) {
  Impl& m = *impl_;
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw Error("image size " + std::to_string(width) + "x" + std::to_string(height) + " out of range (16..8192)");
  m.width = width;
  m.height = height;
  m.samples = samples > 1 ? samples : 1;
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!m.ctx) throw Error("OSMesa: cannot create an OpenGL 3.3 core context");
  m.buffer.assign(static_cast<size_t>(width) * height * 4, 0);
  m.make_current();
  last_version = reinterpret_cast<const char*>(glGetString(GL_VERSION));

  m.body_prog = link(body_vs, body_fs);
  m.water_prog = link(water_vs, water_fs);

  // One static vertex buffer of every body's fan-triangulated faces in the
  // body frame, three vertices a triangle (body index, and barycentric
  // coordinates that mark which triangle sides are polygon edges).
  struct Vertex {
    float x, y, z;
    std::int32_t body;
    std::uint8_t edge[4];
  };
  std::vector<Vertex> verts;
  m.bodies = scene.body_count();
  m.water = scene.water;
  m.water_z = scene.water_z;
  for (int b = 0; b < m.bodies; ++b) {
    const auto& s = scene.shapes[b];
    for (const auto& f : s.faces) {
      const size_t n = f.size();
      for (size_t k = 1; k + 1 < n; ++k) {
        const int idx[3] = {f[0], f[k], f[k + 1]};
        // Side opposite corner j: opposite 0 is (k, k+1), always a polygon
        // edge; opposite 1 is (k+1, 0), an edge only for the last triangle;
        // opposite 2 is (0, k), an edge only for the first.
        const bool real[3] = {true, k + 2 == n, k == 1};
        for (int j = 0; j < 3; ++j) {
          const Vec3& p = s.vertices[idx[j]];
          Vertex v{float(p.x()), float(p.y()), float(p.z()), b, {0, 0, 0, 0}};
          for (int c = 0; c < 3; ++c) v.edge[c] = (c == j || !real[c]) ? 255 : 0;
          verts.push_back(v);
        }
      }
    }
  }
  m.vertex_count = static_cast<GLsizei>(verts.size());

  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, verts.size() * sizeof(Vertex), verts.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribIPointer(1, 1, GL_INT, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, body)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, edge)));

  glGenBuffers(1, &m.body_tbo_buf);
  glBindBuffer(GL_TEXTURE_BUFFER, m.body_tbo_buf);
  glBufferData(GL_TEXTURE_BUFFER, std::max(1, m.bodies) * 12 * sizeof(float), nullptr, GL_STREAM_DRAW);
  glGenTextures(1, &m.body_tex);
  glBindTexture(GL_TEXTURE_BUFFER, m.body_tex);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, m.body_tbo_buf);

  glGenVertexArrays(1, &m.water_vao);
  glBindVertexArray(m.water_vao);
  glGenBuffers(1, &m.water_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.water_vbo);
  glBufferData(GL_ARRAY_BUFFER, 4 * 3 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);

  if (m.samples > 1) {
    glGenFramebuffers(1, &m.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
    glGenRenderbuffers(1, &m.colour_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, m.colour_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, m.samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.colour_rb);
    glGenRenderbuffers(1, &m.depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, m.depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, m.samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("OSMesa: multisampled framebuffer incomplete (try samples = 1)");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  if (GLenum e = glGetError(); e != GL_NO_ERROR) throw Error("OpenGL error " + std::to_string(e) + " setting up icerender");
}

Renderer::~Renderer() {
  if (impl_ && impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
std::string Renderer::gl_version() { return last_version; }

Image Renderer::draw(const RunFrame& frame, const std::vector<Rgb>& colours, const Camera& camera, const Box& water_box,
                     const DrawOptions& opt) {
  Impl& m = *impl_;
  if (static_cast<int>(frame.position.size()) != m.bodies || static_cast<int>(frame.orientation.size()) != m.bodies ||
      static_cast<int>(colours.size()) != m.bodies)
    throw Error("frame or colours do not match the scene's " + std::to_string(m.bodies) + " bodies");
  m.make_current();

  // Per-frame body data: 3 RGBA32F texels a body.
  m.body_data.resize(static_cast<size_t>(std::max(1, m.bodies)) * 12);
  for (int i = 0; i < m.bodies; ++i) {
    float* d = &m.body_data[static_cast<size_t>(i) * 12];
    const Vec3& p = frame.position[i];
    Quat q = frame.orientation[i].normalized();
    d[0] = float(p.x()); d[1] = float(p.y()); d[2] = float(p.z()); d[3] = 1.0f;
    d[4] = float(q.w()); d[5] = float(q.x()); d[6] = float(q.y()); d[7] = float(q.z());
    d[8] = colours[i].r; d[9] = colours[i].g; d[10] = colours[i].b; d[11] = 1.0f;
  }
  glBindBuffer(GL_TEXTURE_BUFFER, m.body_tbo_buf);
  glBufferData(GL_TEXTURE_BUFFER, m.body_data.size() * sizeof(float), m.body_data.data(), GL_STREAM_DRAW);

  // Clip planes over the bodies and the water plane.
  Box all = water_box;
  Box water = water_box;
  if (!water.empty()) {
    water.lo.z() = water.hi.z() = m.water_z;
    Vec3 pad = (water.hi - water.lo) * opt.water_margin;
    double p = std::max(pad.x(), pad.y());
    water.lo -= Vec3(p, p, 0);
    water.hi += Vec3(p, p, 0);
    all.add(water);
  }
  double n = 0.01, f = 100.0;
  if (!all.empty()) clip_planes(camera, all, &n, &f);
  const double aspect = static_cast<double>(m.width) / m.height;
  Eigen::Matrix4f vp = to_float(projection_matrix(camera, aspect, n, f) * view_matrix(camera));

  glBindFramebuffer(GL_FRAMEBUFFER, m.samples > 1 ? m.fbo : 0);
  glViewport(0, 0, m.width, m.height);
  glClearColor(opt.background.r, opt.background.g, opt.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  // Closed convex bodies with faces counter-clockwise from outside (the run
  // file's contract): back faces are never visible, so culling them halves
  // the triangles the rasteriser sets up.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);

  glUseProgram(m.body_prog);
  glUniformMatrix4fv(glGetUniformLocation(m.body_prog, "u_view_proj"), 1, GL_FALSE, vp.data());
  glUniform3f(glGetUniformLocation(m.body_prog, "u_eye"), float(camera.eye.x()), float(camera.eye.y()),
              float(camera.eye.z()));
  glUniform1i(glGetUniformLocation(m.body_prog, "u_bodies"), 0);
  glUniform1f(glGetUniformLocation(m.body_prog, "u_edge_darkness"), opt.edges ? opt.edge_darkness : 0.0f);
  glUniform1f(glGetUniformLocation(m.body_prog, "u_edge_width"), std::max(opt.edge_width, 0.5f));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, m.body_tex);
  glBindVertexArray(m.vao);
  glDrawArrays(GL_TRIANGLES, 0, m.vertex_count);

  // Translucent water last: blended over what is below it, depth not written.
  if (m.water && !water.empty() && opt.water_alpha > 0) {
    const float z = static_cast<float>(m.water_z);
    float q[12] = {float(water.lo.x()), float(water.lo.y()), z, float(water.hi.x()), float(water.lo.y()), z,
                   float(water.lo.x()), float(water.hi.y()), z, float(water.hi.x()), float(water.hi.y()), z};
    glUseProgram(m.water_prog);
    glUniformMatrix4fv(glGetUniformLocation(m.water_prog, "u_view_proj"), 1, GL_FALSE, vp.data());
    glUniform4f(glGetUniformLocation(m.water_prog, "u_colour"), water_colour.r, water_colour.g, water_colour.b,
                opt.water_alpha);
    glBindVertexArray(m.water_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.water_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof q, q);
    glDisable(GL_CULL_FACE);  // seen from above or below
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);

  if (m.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  if (GLenum e = glGetError(); e != GL_NO_ERROR) throw Error("OpenGL error " + std::to_string(e) + " drawing a frame");

  Image img(m.width, m.height);
  const size_t row = static_cast<size_t>(m.width) * 4;
  for (int y = 0; y < m.height; ++y)
    std::memcpy(img.at(0, y), &m.buffer[(m.height - 1 - y) * row], row);
  return img;
}

}  // namespace ice::render
