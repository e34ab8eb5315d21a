// The plain description of one frame (MuJoCo's mjvScene in spirit): what to draw, in what
// colour, where. Builders (views.h) fill it from engine / toy-model data; the GL renderer
// (gl_renderer.h) only reads it. No GL here, so builders are tested without a context.
//
// Conventions: 2D items are in pixels, origin at the top-left corner, y down. 3D scenes are in
// the paper's axes (x1 flow, x2 gradient, x3 vorticity) in units of the bead diameter a; the
// renderer maps x2 up on screen.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bp::render {

/// A colour, linear 0..1 components, straight (not premultiplied) alpha.
struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

/// A point in pixels (origin top-left, y down).
struct P2 {
  float x = 0, y = 0;
};

/// An axis-aligned rectangle in pixels.
struct Rect {
  float x = 0, y = 0, w = 0, h = 0;  ///< top-left corner and size [px]
  bool empty() const { return w <= 0 || h <= 0; }
};

using Vec3f = std::array<float, 3>;

/// A shaded sphere (drawn as a ray-cast impostor).
struct Sphere {
  Vec3f center{};     ///< [a]
  float radius = 0.5; ///< [a]
  Rgba color;
};

/// A shaded tube (a camera-facing ribbon shaded like a cylinder): force-chain segments, cell edges.
struct Tube {
  Vec3f a{}, b{};      ///< end points [a]
  float radius = 0.05; ///< [a]
  Rgba color;
};

/// An orbit camera looking at `target`.
struct Camera {
  Vec3f target{};         ///< point looked at [a]
  float distance = 10;    ///< from target [a]
  float azimuth = 30;     ///< about the x2 (screen-up) axis, from +x3 towards +x1 [deg]
  float elevation = 20;   ///< above the x1-x3 plane [deg]
  float fovY = 30;        ///< vertical field of view [deg]
};

/// A 3D panel: spheres and tubes seen by a camera, drawn into `viewport`.
struct Scene3D {
  Rect viewport;                 ///< where in the frame [px]
  Camera camera;
  Rgba background{1, 1, 1, 1};   ///< cleared inside the viewport
  std::vector<Sphere> spheres;
  std::vector<Tube> tubes;
};

/// A vertex of a filled triangle (per-vertex colours are interpolated).
struct FillVertex {
  P2 p;
  Rgba color;
};

/// A polyline of constant width, optionally clipped to a rectangle (plot areas).
struct Polyline {
  std::vector<P2> points;
  Rgba color;
  float width = 1;  ///< [px]
  float dash = 0;   ///< dash length [px]; 0 = solid
  Rect clip;        ///< empty: no clipping
};

/// A line of text (UTF-8; DejaVu Sans covers Greek and the math symbols used).
struct Text {
  P2 pos;                 ///< anchor [px]
  std::string text;
  float size = 14;        ///< em size [px]
  Rgba color;
  float alignX = 0;       ///< 0: anchor at the left end, 0.5: centre, 1: right end
  float alignY = 1;       ///< 0: anchor at the cap top, 0.5: middle of the caps, 1: baseline
  bool vertical = false;  ///< rotated 90° counter-clockwise (reads bottom to top)
};

/// One frame. Drawing order: background, 3D scenes, fills, lines, overlays, texts.
struct Frame {
  int width = 1280, height = 720;  ///< [px]
  Rgba background{1, 1, 1, 1};
  std::vector<Scene3D> scenes;
  std::vector<FillVertex> fills;     ///< triangles (3 vertices each): panels, plot cells, colour bars
  std::vector<Polyline> lines;       ///< axes, grids, curves
  std::vector<FillVertex> overlays;  ///< triangles drawn over the lines: markers, arrow heads
  std::vector<Text> texts;

  /// Helpers to append primitives.
  void fillRect(const Rect& r, const Rgba& c, bool overlay = false);
  void fillTriangle(P2 a, P2 b, P2 c, const Rgba& col, bool overlay = false);
  void line(P2 a, P2 b, const Rgba& c, float width = 1, const Rect& clip = {});
  void text(P2 pos, std::string s, float size, const Rgba& c, float alignX = 0, float alignY = 1,
            bool vertical = false);
};

/// An RGB image, 8 bits per channel, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  ///< width*height*3 bytes
};

}  // namespace bp::render
