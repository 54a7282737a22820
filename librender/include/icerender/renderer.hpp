// The OSMesa renderer: one static vertex buffer holding every body's
// body-frame triangles with its body index, and per frame one texture
// buffer of body poses and colours that the vertex shader reads. So a frame
// costs one upload of 12 floats per body and one draw call, whatever the
// number of distinct shapes. Faces are flat-shaded (normal from screen-space
// derivatives) with dark anti-aliased polygon edges drawn in the fragment
// shader (barycentric distance; faded on faces a few pixels across), back
// faces culled, the water surface a translucent plane; 4x multisampling.
#pragma once
#include <memory>
#include <vector>

#include "icerender/camera.hpp"
#include "icerender/colour.hpp"
#include "icerender/image.hpp"
#include "icerender/scene.hpp"

namespace ice::render {

struct DrawOptions {
  bool edges = true;
  float edge_darkness = 0.55f;  // edge colour = face colour x (1 - darkness)
  float edge_width = 1.0f;      // [px]; icerender scales it with the output DPI
  Rgb background{1.0f, 1.0f, 1.0f};
  float water_alpha = 0.45f;
  double water_margin = 0.08;   // the water plane covers the scene box plus this fraction each side
};

class Renderer {
 public:
  // Throws ice::Error if OSMesa or the GL 3.3+ features are not available.
  Renderer(const SceneModel& scene, int width, int height, int samples = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // `water_box` is the extent the water plane covers (usually the sequence's
  // scene box). Colours: one per body.
  Image draw(const RunFrame& frame, const std::vector<Rgb>& colours, const Camera& camera, const Box& water_box,
             const DrawOptions& options = {});

  int width() const;
  int height() const;
  static std::string gl_version();  // of the last created context ("" before)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ice::render
