// OpenGL 3.3 core drawing of a Frame. Spheres are ray-cast impostors (one instanced quad
// each, exact silhouette and depth), tubes are camera-facing ribbons shaded like cylinders,
// 2D items are triangles in pixel space, text is quads from the FreeType atlas.
#include "beadpack/render/gl_renderer.h"

#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "beadpack/render/font.h"

namespace bp::render {

namespace {

// The GL entry points we use, loaded through the caller's loader.
#define BP_GL_FUNCTIONS(X)                                              \
  X(PFNGLGETSTRINGPROC, GetString)                                      \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                  \
  X(PFNGLGETERRORPROC, GetError)                                        \
  X(PFNGLVIEWPORTPROC, Viewport)                                        \
  X(PFNGLSCISSORPROC, Scissor)                                          \
  X(PFNGLENABLEPROC, Enable)                                            \
  X(PFNGLDISABLEPROC, Disable)                                          \
  X(PFNGLCLEARPROC, Clear)                                              \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                    \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                      \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                      \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                      \
  X(PFNGLFINISHPROC, Finish)                                            \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                  \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                    \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                          \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                    \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                          \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                    \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                              \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                    \
  X(PFNGLBUFFERDATAPROC, BufferData)                                    \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)          \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                  \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)                  \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                    \
  X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                  \
  X(PFNGLCREATESHADERPROC, CreateShader)                                \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                              \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                  \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                        \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                              \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                              \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                  \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                      \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                    \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                    \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                        \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                      \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                      \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                  \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                            \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                  \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                              \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                    \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                              \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                          \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                    \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                          \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)          \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)            \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                          \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                        \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                  \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                        \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)

struct Gl {
#define BP_DECLARE(type, name) type name = nullptr;
  BP_GL_FUNCTIONS(BP_DECLARE)
#undef BP_DECLARE
  void load(GlLoader loader) {
#define BP_LOAD(type, name)                                                          \
  name = reinterpret_cast<type>(loader("gl" #name));                                 \
  if (!name) throw GlError("OpenGL function gl" #name " not available (need GL 3.3 core)");
    BP_GL_FUNCTIONS(BP_LOAD)
#undef BP_LOAD
  }
};

using Mat4 = std::array<float, 16>;  // column-major

Mat4 lookAt(const Vec3f& eye, const Vec3f& target, Vec3f up) {
  auto sub = [](Vec3f a, Vec3f b) { return Vec3f{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto cross = [](Vec3f a, Vec3f b) {
    return Vec3f{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto normalize = [](Vec3f a) {
    float n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    return n > 0 ? Vec3f{a[0] / n, a[1] / n, a[2] / n} : a;
  };
  auto dot = [](Vec3f a, Vec3f b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  Vec3f f = normalize(sub(target, eye));
  Vec3f s = normalize(cross(f, up));
  Vec3f u = cross(s, f);
  return {s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

Mat4 perspective(float fovYdeg, float aspect, float znear, float zfar) {
  float t = 1.0f / std::tan(fovYdeg * float(M_PI) / 360.0f);
  Mat4 m{};
  m[0] = t / aspect;
  m[5] = t;
  m[10] = (zfar + znear) / (znear - zfar);
  m[11] = -1;
  m[14] = 2 * zfar * znear / (znear - zfar);
  return m;
}

const char* kSphereVs = R"(#version 330 core
layout(location = 0) in vec2 corner;
layout(location = 1) in vec4 sphere;   // centre, radius
layout(location = 2) in vec4 color;
uniform mat4 view;
uniform mat4 proj;
out Sphere { vec3 centre; float radius; vec3 pos; vec4 color; } v;  // to the fragment shader
void main() {
  vec3 c = (view * vec4(sphere.xyz, 1.0)).xyz;
  float r = sphere.w;
  // A quad facing the eye in front of the sphere: it covers the perspective silhouette.
  vec3 p = c + vec3(corner * r * 1.08, r);
  v.centre = c; v.radius = r; v.pos = p; v.color = color;
  gl_Position = proj * vec4(p, 1.0);
}
)";
const char* kSphereFs = R"(#version 330 core
in Sphere { vec3 centre; float radius; vec3 pos; vec4 color; } v;
uniform mat4 proj;
out vec4 frag;
void main() {
  vec3 d = normalize(v.pos);          // ray from the eye (origin of view space)
  float b = dot(d, v.centre);
  float disc = b * b - dot(v.centre, v.centre) + v.radius * v.radius;
  if (disc < 0.0) discard;
  vec3 hit = d * (b - sqrt(disc));
  vec3 n = (hit - v.centre) / v.radius;
  vec3 l = normalize(vec3(0.35, 0.75, 0.55));
  float diff = max(dot(n, l), 0.0);
  float spec = pow(max(dot(reflect(-l, n), -d), 0.0), 40.0);
  vec4 clip = proj * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
  frag = vec4(v.color.rgb * (0.38 + 0.62 * diff) + vec3(0.22 * spec), 1.0);
}
)";
const char* kTubeVs = R"(#version 330 core
layout(location = 0) in vec2 corner;   // x: 0 at a, 1 at b; y: side -1..1
layout(location = 1) in vec4 endA;     // a, radius
layout(location = 2) in vec3 endB;
layout(location = 3) in vec4 color;
uniform mat4 view;
uniform mat4 proj;
out Tube { float side; vec4 color; } v;  // to the fragment shader
void main() {
  vec3 a = (view * vec4(endA.xyz, 1.0)).xyz;
  vec3 b = (view * vec4(endB, 1.0)).xyz;
  vec3 p = mix(a, b, corner.x);
  vec3 side = cross(b - a, -p);
  float len = length(side);
  side = len > 1e-12 ? side / len : vec3(1.0, 0.0, 0.0);
  p += side * corner.y * endA.w;
  v.side = corner.y; v.color = color;
  gl_Position = proj * vec4(p, 1.0);
}
)";
const char* kTubeFs = R"(#version 330 core
in Tube { float side; vec4 color; } v;
out vec4 frag;
void main() {
  float s = sqrt(max(0.0, 1.0 - v.side * v.side));  // cosine of the cylinder normal to the eye
  float hl = pow(max(0.0, 1.0 - abs(v.side + 0.35)), 12.0);
  frag = vec4(v.color.rgb * (0.45 + 0.55 * s) + vec3(0.18 * hl), 1.0);
}
)";
const char* k2dVs = R"(#version 330 core
layout(location = 0) in vec2 pos;    // pixels, y down
layout(location = 1) in vec4 color;
layout(location = 2) in vec2 uv;
uniform vec2 size;
out Flat { vec4 color; vec2 uv; } v;  // to the fragment shader
void main() {
  v.color = color; v.uv = uv;
  gl_Position = vec4(2.0 * pos.x / size.x - 1.0, 1.0 - 2.0 * pos.y / size.y, 0.0, 1.0);
}
)";
const char* k2dFs = R"(#version 330 core
in Flat { vec4 color; vec2 uv; } v;
uniform int textured;
uniform sampler2D atlas;
out vec4 frag;
void main() {
  float a = textured == 1 ? texture(atlas, v.uv).r : 1.0;
  frag = vec4(v.color.rgb, v.color.a * a);
}
)";

struct Vertex2 {
  float x, y, r, g, b, a, u, v;
};

}  // namespace

struct GlRenderer::Impl {
  Gl gl;
  FontAtlas font;
  GLuint sphereProg = 0, tubeProg = 0, prog2d = 0;
  GLuint quadVbo = 0, sphereVao = 0, sphereVbo = 0, tubeVao = 0, tubeVbo = 0, vao2d = 0, vbo2d = 0;
  GLuint atlasTex = 0;
  int atlasGeneration = -1;
  // Offscreen target.
  int samples = 4, fbW = 0, fbH = 0;
  GLuint msFbo = 0, msColor = 0, msDepth = 0, outFbo = 0, outColor = 0;

  Impl(GlLoader loader, const RendererDef& def) : font(def.fontPath) {
    gl.load(loader);
    GLint maxSamples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples = std::max(0, std::min(def.samples, int(maxSamples)));
    sphereProg = program(kSphereVs, kSphereFs);
    tubeProg = program(kTubeVs, kTubeFs);
    prog2d = program(k2dVs, k2dFs);
    setupBuffers();
    gl.GenTextures(1, &atlasTex);
    gl.BindTexture(GL_TEXTURE_2D, atlasTex);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  ~Impl() {
    releaseTarget();
    GLuint bufs[] = {quadVbo, sphereVbo, tubeVbo, vbo2d};
    gl.DeleteBuffers(4, bufs);
    GLuint vaos[] = {sphereVao, tubeVao, vao2d};
    gl.DeleteVertexArrays(3, vaos);
    gl.DeleteTextures(1, &atlasTex);
    gl.DeleteProgram(sphereProg);
    gl.DeleteProgram(tubeProg);
    gl.DeleteProgram(prog2d);
  }

  // Throws GlError with the driver's log on one line when `status` (a shader's compile or a
  // program's link status, read with getiv) is false.
  template <class GetIv, class GetLog>
  static void requireStatus(GLuint object, GLenum status, GetIv getiv, GetLog getLog, const char* what) {
    GLint ok = 0;
    getiv(object, status, &ok);
    if (ok) return;
    char log[2048] = {};
    getLog(object, sizeof log, nullptr, log);
    for (char& c : log) if (c == '\n') c = ' ';
    throw GlError(std::string(what) + log);
  }
  GLuint shader(GLenum type, const char* src) {
    GLuint s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &src, nullptr);
    gl.CompileShader(s);
    requireStatus(s, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, "shader compile error: ");
    return s;
  }
  GLuint program(const char* vs, const char* fs) {
    GLuint v = shader(GL_VERTEX_SHADER, vs), f = shader(GL_FRAGMENT_SHADER, fs);
    GLuint p = gl.CreateProgram();
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    requireStatus(p, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, "shader link error: ");
    return p;
  }

  void setupBuffers() {
    const float sphereCorners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    const float tubeCorners[] = {0, -1, 1, -1, 0, 1, 1, 1};
    gl.GenBuffers(1, &quadVbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, quadVbo);
    float both[16];
    std::memcpy(both, sphereCorners, sizeof sphereCorners);
    std::memcpy(both + 8, tubeCorners, sizeof tubeCorners);
    gl.BufferData(GL_ARRAY_BUFFER, sizeof both, both, GL_STATIC_DRAW);

    // Spheres: corner (per vertex), centre+radius and colour (per instance).
    gl.GenVertexArrays(1, &sphereVao);
    gl.BindVertexArray(sphereVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, quadVbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    gl.GenBuffers(1, &sphereVbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, sphereVbo);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Sphere), reinterpret_cast<void*>(offsetof(Sphere, center)));
    gl.VertexAttribDivisor(1, 1);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Sphere), reinterpret_cast<void*>(offsetof(Sphere, color)));
    gl.VertexAttribDivisor(2, 1);

    // Tubes: Tube is {a[3], b[3], radius, color}; the shader wants (a, radius) and b.
    gl.GenVertexArrays(1, &tubeVao);
    gl.BindVertexArray(tubeVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, quadVbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<void*>(8 * sizeof(float)));
    gl.GenBuffers(1, &tubeVbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, tubeVbo);
    const GLsizei ts = 12 * sizeof(float);  // a(3) radius(1) b(3) pad(1) color(4)
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, ts, nullptr);
    gl.VertexAttribDivisor(1, 1);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, ts, reinterpret_cast<void*>(4 * sizeof(float)));
    gl.VertexAttribDivisor(2, 1);
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, ts, reinterpret_cast<void*>(8 * sizeof(float)));
    gl.VertexAttribDivisor(3, 1);

    gl.GenVertexArrays(1, &vao2d);
    gl.BindVertexArray(vao2d);
    gl.GenBuffers(1, &vbo2d);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo2d);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex2), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex2), reinterpret_cast<void*>(2 * sizeof(float)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex2), reinterpret_cast<void*>(6 * sizeof(float)));
    gl.BindVertexArray(0);
  }

  void releaseTarget() {
    if (msFbo) gl.DeleteFramebuffers(1, &msFbo);
    if (outFbo) gl.DeleteFramebuffers(1, &outFbo);
    GLuint rbs[] = {msColor, msDepth, outColor};
    for (GLuint rb : rbs)
      if (rb) gl.DeleteRenderbuffers(1, &rb);
    msFbo = outFbo = msColor = msDepth = outColor = 0;
    fbW = fbH = 0;
  }

  void ensureTarget(int w, int h) {
    if (w == fbW && h == fbH) return;
    releaseTarget();
    auto rb = [&](GLuint& id, GLenum fmt, int s) {
      gl.GenRenderbuffers(1, &id);
      gl.BindRenderbuffer(GL_RENDERBUFFER, id);
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, s, fmt, w, h);
    };
    rb(msColor, GL_RGBA8, samples);
    rb(msDepth, GL_DEPTH_COMPONENT24, samples);
    gl.GenFramebuffers(1, &msFbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msFbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColor);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msDepth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("multisampled framebuffer incomplete");
    rb(outColor, GL_RGBA8, 0);
    gl.GenFramebuffers(1, &outFbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, outFbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, outColor);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("resolve framebuffer incomplete");
    fbW = w;
    fbH = h;
  }

  // --- 3D ---

  void drawScene(const Scene3D& sc, int H) {
    const Rect& r = sc.viewport;
    if (r.empty()) return;
    int x = int(std::lround(r.x)), w = int(std::lround(r.x + r.w)) - x;
    int yTop = int(std::lround(r.y)), h = int(std::lround(r.y + r.h)) - yTop;
    int y = H - yTop - h;
    gl.Viewport(x, y, w, h);
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(x, y, w, h);
    gl.ClearColor(sc.background.r, sc.background.g, sc.background.b, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);

    const Camera& c = sc.camera;
    float az = c.azimuth * float(M_PI) / 180, el = c.elevation * float(M_PI) / 180;
    Vec3f eye{c.target[0] + c.distance * std::cos(el) * std::sin(az), c.target[1] + c.distance * std::sin(el),
              c.target[2] + c.distance * std::cos(el) * std::cos(az)};
    Mat4 view = lookAt(eye, c.target, {0, 1, 0});
    float znear = std::max(0.05f, 0.05f * c.distance), zfar = 4 * c.distance + 100;
    Mat4 proj = perspective(c.fovY, float(w) / float(std::max(1, h)), znear, zfar);

    if (!sc.spheres.empty()) {
      gl.UseProgram(sphereProg);
      gl.UniformMatrix4fv(gl.GetUniformLocation(sphereProg, "view"), 1, GL_FALSE, view.data());
      gl.UniformMatrix4fv(gl.GetUniformLocation(sphereProg, "proj"), 1, GL_FALSE, proj.data());
      gl.BindVertexArray(sphereVao);
      gl.BindBuffer(GL_ARRAY_BUFFER, sphereVbo);
      gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(sc.spheres.size() * sizeof(Sphere)), sc.spheres.data(), GL_STREAM_DRAW);
      gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(sc.spheres.size()));
    }
    if (!sc.tubes.empty()) {
      std::vector<float> data;
      data.reserve(sc.tubes.size() * 12);
      for (const Tube& t : sc.tubes) {
        float v[12] = {t.a[0], t.a[1], t.a[2], t.radius, t.b[0], t.b[1], t.b[2], 0,
                       t.color.r, t.color.g, t.color.b, t.color.a};
        data.insert(data.end(), v, v + 12);
      }
      gl.UseProgram(tubeProg);
      gl.UniformMatrix4fv(gl.GetUniformLocation(tubeProg, "view"), 1, GL_FALSE, view.data());
      gl.UniformMatrix4fv(gl.GetUniformLocation(tubeProg, "proj"), 1, GL_FALSE, proj.data());
      gl.BindVertexArray(tubeVao);
      gl.BindBuffer(GL_ARRAY_BUFFER, tubeVbo);
      gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
      gl.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(sc.tubes.size()));
    }
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_SCISSOR_TEST);
  }

  // --- 2D ---

  static void pushTri(std::vector<Vertex2>& out, const FillVertex* v) {
    for (int k = 0; k < 3; ++k)
      out.push_back({v[k].p.x, v[k].p.y, v[k].color.r, v[k].color.g, v[k].color.b, v[k].color.a, 0, 0});
  }

  static void pushQuad(std::vector<Vertex2>& out, P2 a, P2 b, float w, const Rgba& c, float cap) {
    float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    if (len <= 0) return;
    float ux = dx / len, uy = dy / len, nx = -uy * w / 2, ny = ux * w / 2;
    a = {a.x - ux * cap, a.y - uy * cap};
    b = {b.x + ux * cap, b.y + uy * cap};
    Vertex2 q[4] = {{a.x + nx, a.y + ny, c.r, c.g, c.b, c.a, 0, 0}, {a.x - nx, a.y - ny, c.r, c.g, c.b, c.a, 0, 0},
                    {b.x + nx, b.y + ny, c.r, c.g, c.b, c.a, 0, 0}, {b.x - nx, b.y - ny, c.r, c.g, c.b, c.a, 0, 0}};
    out.insert(out.end(), {q[0], q[1], q[2], q[1], q[3], q[2]});
  }

  static void polylineTriangles(const Polyline& pl, std::vector<Vertex2>& out) {
    // Opaque lines get square caps (they hide the joints); translucent ones would double-blend.
    float cap = pl.color.a >= 1 && pl.dash <= 0 ? pl.width / 2 : 0;
    if (pl.dash <= 0) {
      for (size_t i = 0; i + 1 < pl.points.size(); ++i) pushQuad(out, pl.points[i], pl.points[i + 1], pl.width, pl.color, cap);
      return;
    }
    // Dashes: on for `dash` px, off for 0.6 dash, continued along the polyline.
    float on = pl.dash, off = 0.6f * pl.dash, phase = 0;
    bool drawing = true;
    for (size_t i = 0; i + 1 < pl.points.size(); ++i) {
      P2 a = pl.points[i], b = pl.points[i + 1];
      float dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy), s = 0;
      while (s < len) {
        float remaining = (drawing ? on : off) - phase, step = std::min(remaining, len - s);
        if (drawing) pushQuad(out, {a.x + dx * s / len, a.y + dy * s / len}, {a.x + dx * (s + step) / len, a.y + dy * (s + step) / len}, pl.width, pl.color, 0);
        s += step;
        phase += step;
        if (phase >= (drawing ? on : off) - 1e-4f) phase = 0, drawing = !drawing;
      }
    }
  }

  void draw2d(const std::vector<Vertex2>& v, int W, int H, bool textured, const Rect* clip) {
    if (v.empty()) return;
    if (clip && !clip->empty()) {
      gl.Enable(GL_SCISSOR_TEST);
      int x = int(std::floor(clip->x)), y = int(std::floor(clip->y));
      int w = int(std::ceil(clip->x + clip->w)) - x, h = int(std::ceil(clip->y + clip->h)) - y;
      gl.Scissor(x, H - y - h, w, h);
    }
    gl.UseProgram(prog2d);
    gl.Uniform2f(gl.GetUniformLocation(prog2d, "size"), float(W), float(H));
    gl.Uniform1i(gl.GetUniformLocation(prog2d, "textured"), textured ? 1 : 0);
    gl.Uniform1i(gl.GetUniformLocation(prog2d, "atlas"), 0);
    gl.BindVertexArray(vao2d);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo2d);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(Vertex2)), v.data(), GL_STREAM_DRAW);
    gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(v.size()));
    if (clip && !clip->empty()) gl.Disable(GL_SCISSOR_TEST);
  }

  void textTriangles(const Text& t, std::vector<Vertex2>& out) {
    int px = std::max(4, int(std::lround(t.size)));
    std::vector<uint32_t> cps = decodeUtf8(t.text);
    float width = 0;
    for (uint32_t cp : cps) width += font.glyph(cp, px).advance;
    float cap = font.capHeight(px);
    // Local frame: u along the baseline, v up. Screen: dir and up vectors (y down).
    P2 dir = t.vertical ? P2{0, -1} : P2{1, 0}, up = t.vertical ? P2{-1, 0} : P2{0, -1};
    float u0 = -t.alignX * width, v0 = -cap * (1 - t.alignY);
    // Snap the anchor to whole pixels so glyphs stay crisp (nearest-neighbour atlas).
    P2 o{std::round(t.pos.x + dir.x * u0 + up.x * v0), std::round(t.pos.y + dir.y * u0 + up.y * v0)};
    float pen = 0, inv = 1.0f / float(font.size());
    const Rgba& c = t.color;
    for (uint32_t cp : cps) {
      const Glyph& g = font.glyph(cp, px);
      if (g.w > 0 && g.h > 0) {
        float ua = std::round(pen) + float(g.bearingX), ub = ua + float(g.w);
        float va = float(g.bearingY), vb = va - float(g.h);
        auto at = [&](float u, float v) { return P2{o.x + dir.x * u + up.x * v, o.y + dir.y * u + up.y * v}; };
        P2 p00 = at(ua, va), p10 = at(ub, va), p01 = at(ua, vb), p11 = at(ub, vb);
        float s0 = float(g.x) * inv, s1 = float(g.x + g.w) * inv, t0 = float(g.y) * inv, t1 = float(g.y + g.h) * inv;
        Vertex2 q[4] = {{p00.x, p00.y, c.r, c.g, c.b, c.a, s0, t0}, {p10.x, p10.y, c.r, c.g, c.b, c.a, s1, t0},
                        {p01.x, p01.y, c.r, c.g, c.b, c.a, s0, t1}, {p11.x, p11.y, c.r, c.g, c.b, c.a, s1, t1}};
        out.insert(out.end(), {q[0], q[1], q[2], q[1], q[3], q[2]});
      }
      pen += g.advance;
    }
  }

  void drawFrame(const Frame& f) {
    const int W = f.width, H = f.height;
    gl.Viewport(0, 0, W, H);
    gl.Disable(GL_SCISSOR_TEST);
    gl.ClearColor(f.background.r, f.background.g, f.background.b, 1);
    gl.DepthMask(GL_TRUE);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const Scene3D& sc : f.scenes) drawScene(sc, H);

    gl.Viewport(0, 0, W, H);
    gl.Disable(GL_DEPTH_TEST);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    std::vector<Vertex2> v;
    auto fills = [&](const std::vector<FillVertex>& src) {
      v.clear();
      for (size_t i = 0; i + 2 < src.size(); i += 3) pushTri(v, &src[i]);
      draw2d(v, W, H, false, nullptr);
    };
    fills(f.fills);
    // Lines, batched while the clip rectangle stays the same.
    v.clear();
    Rect clip;
    for (const Polyline& pl : f.lines) {
      bool same = pl.clip.x == clip.x && pl.clip.y == clip.y && pl.clip.w == clip.w && pl.clip.h == clip.h;
      if (!same) {
        draw2d(v, W, H, false, &clip);
        v.clear();
        clip = pl.clip;
      }
      polylineTriangles(pl, v);
    }
    draw2d(v, W, H, false, &clip);
    fills(f.overlays);
    // Text: lay out first (it may add glyphs to the atlas), then upload the atlas, then draw.
    v.clear();
    for (const Text& t : f.texts) textTriangles(t, v);
    if (font.generation() != atlasGeneration) {  // glyphs were evicted: lay out again
      v.clear();
      for (const Text& t : f.texts) textTriangles(t, v);
    }
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, atlasTex);
    if (font.dirty() || font.generation() != atlasGeneration) {
      gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.size(), font.size(), 0, GL_RED, GL_UNSIGNED_BYTE, font.pixels().data());
      font.markClean();
      atlasGeneration = font.generation();
    }
    draw2d(v, W, H, true, nullptr);
    gl.Disable(GL_BLEND);
    gl.BindVertexArray(0);
  }
};

GlRenderer::GlRenderer(GlLoader loader, const RendererDef& def) : impl_(std::make_unique<Impl>(loader, def)) {}
GlRenderer::~GlRenderer() = default;

void GlRenderer::draw(const Frame& frame) { impl_->drawFrame(frame); }

Image GlRenderer::render(const Frame& frame) {
  Impl& m = *impl_;
  if (frame.width <= 0 || frame.height <= 0) throw GlError("frame size must be positive");
  m.ensureTarget(frame.width, frame.height);
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.msFbo);
  m.drawFrame(frame);
  m.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.msFbo);
  m.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, m.outFbo);
  m.gl.BlitFramebuffer(0, 0, frame.width, frame.height, 0, 0, frame.width, frame.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, m.outFbo);
  std::vector<uint8_t> rgba(size_t(frame.width) * size_t(frame.height) * 4);
  m.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  m.gl.ReadPixels(0, 0, frame.width, frame.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  m.gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (GLenum e = m.gl.GetError(); e != GL_NO_ERROR) throw GlError("OpenGL error " + std::to_string(int(e)) + " while rendering");
  Image img;
  img.width = frame.width;
  img.height = frame.height;
  img.rgb.resize(size_t(frame.width) * size_t(frame.height) * 3);
  for (int y = 0; y < frame.height; ++y) {  // GL rows are bottom-up
    const uint8_t* src = &rgba[size_t(frame.height - 1 - y) * size_t(frame.width) * 4];
    uint8_t* dst = &img.rgb[size_t(y) * size_t(frame.width) * 3];
    for (int x = 0; x < frame.width; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return img;
}

std::string GlRenderer::glInfo() const {
  auto s = [&](GLenum e) {
    const GLubyte* p = impl_->gl.GetString(e);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string("?");
  };
  return "OpenGL " + s(GL_VERSION) + ", " + s(GL_RENDERER);
}

}  // namespace bp::render
