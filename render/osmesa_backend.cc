// The OSMesa backend: an offscreen OpenGL 3.3 core context (llvmpipe), a multisampled
// framebuffer resolved with glBlitFramebuffer, and glReadPixels. The only file that includes GL.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <malloc.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "backend.h"

namespace snookie::render {
namespace {

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
uniform mat4 view;
uniform mat4 projection;
out vec3 v_normal;
out vec4 v_color;
out float v_distance;
void main() {
  vec4 e = view * vec4(position, 1.0);
  v_normal = mat3(view) * normal;
  v_color = color;
  v_distance = -e.z;
  gl_Position = projection * e;
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 v_normal;
in vec4 v_color;
in float v_distance;
uniform vec3 fog_color;
uniform float fog_density;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  // A key light from the upper left of the camera plus a dim fill; two-sided.
  float key = abs(dot(n, normalize(vec3(-0.35, 0.55, 0.75))));
  float fill = abs(dot(n, vec3(0.0, 0.0, 1.0)));
  vec3 c = v_color.rgb * (0.28 + 0.55 * key + 0.17 * fill);
  float f = exp(-fog_density * v_distance);
  frag = vec4(mix(fog_color, c, clamp(f, 0.0, 1.0)), v_color.a);
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 2) in vec4 color;
uniform mat4 view;
uniform mat4 projection;
out vec4 g_color;
void main() {
  g_color = color;
  gl_Position = projection * view * vec4(position, 1.0);
}
)";

// Expands each segment into a screen-aligned quad of `width` pixels.
const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 g_color[];
uniform vec2 viewport;
uniform float width;
out vec4 f_color;
void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;
  vec2 sa = a.xy / a.w * viewport, sb = b.xy / b.w * viewport;
  vec2 d = sb - sa;
  if (length(d) < 1e-6) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x)) * width;  // viewport is half the size: width/2 each side
  vec2 na = n / viewport * a.w, nb = n / viewport * b.w;
  f_color = g_color[0]; gl_Position = vec4(a.xy + na, a.z, a.w); EmitVertex();
  f_color = g_color[0]; gl_Position = vec4(a.xy - na, a.z, a.w); EmitVertex();
  f_color = g_color[1]; gl_Position = vec4(b.xy + nb, b.z, b.w); EmitVertex();
  f_color = g_color[1]; gl_Position = vec4(b.xy - nb, b.z, b.w); EmitVertex();
  EndPrimitive();
}
)";

const char* kLineFragment = R"(#version 330 core
in vec4 f_color;
out vec4 frag;
void main() { frag = f_color; }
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
    throw std::runtime_error(std::string("GL shader does not compile: ") + log);
  }
  return s;
}

GLuint link(std::initializer_list<GLuint> shaders) {
  const GLuint p = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(p, s);
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("GL program does not link: ") + log);
  }
  for (GLuint s : shaders) glDeleteShader(s);
  return p;
}

void set_matrix(GLuint program, const char* name, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();  // column-major, as GL expects
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, f.data());
}

class OsmesaBackend final : public Backend {
 public:
  ~OsmesaBackend() override {
    if (context_) {
      release_targets();
      OSMesaDestroyContext(context_);
    }
  }
  bool available() const override { return true; }
  std::string name() const override { return "osmesa"; }

  Image draw(const Scene& scene, const Camera& camera, const ViewOptions& o) override {
    if (o.width <= 0 || o.height <= 0 || o.width > 8192 || o.height > 8192) {
      throw std::runtime_error("view size must be 1..8192 pixels on each side");
    }
    ensure_context(o.width, o.height);
    ensure_targets(o.width, o.height, std::clamp(o.samples, 1, max_samples_));

    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? ms_fbo_ : resolve_fbo_);
    glViewport(0, 0, o.width, o.height);
    const Rgba bg = scene.background;
    glClearColor(bg.r / 255.f, bg.g / 255.f, bg.b / 255.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

    const Eigen::Matrix4d view = camera.view();
    const Eigen::Matrix4d proj = camera.projection(static_cast<double>(o.width) / o.height);

    auto use_mesh_program = [&] {
      glUseProgram(mesh_program_);
      set_matrix(mesh_program_, "view", view);
      set_matrix(mesh_program_, "projection", proj);
      glUniform3f(glGetUniformLocation(mesh_program_, "fog_color"), bg.r / 255.f, bg.g / 255.f, bg.b / 255.f);
      glUniform1f(glGetUniformLocation(mesh_program_, "fog_density"), scene.fog && !camera.orthographic ? 0.035f : 0.f);
    };
    glBindVertexArray(vao_);
    if (!scene.triangles.empty()) {
      use_mesh_program();
      upload(scene.triangles.data(), scene.triangles.size() * sizeof(SceneVertex), sizeof(SceneVertex),
             offsetof(SceneVertex, color), true, vbo_);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.triangles.size()));
    }
    if (!scene.indices.empty()) {
      use_mesh_program();
      glBindVertexArray(indexed_vao_);
      upload(scene.indexed_vertices.data(), scene.indexed_vertices.size() * sizeof(SceneVertex), sizeof(SceneVertex),
             offsetof(SceneVertex, color), true, indexed_vbo_);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.indices.size() * sizeof(std::uint32_t)),
                   scene.indices.data(), GL_STREAM_DRAW);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(scene.indices.size()), GL_UNSIGNED_INT, nullptr);
      glBindVertexArray(vao_);
    }
    if (!scene.lines.empty()) {
      if (scene.lines_on_top) glDisable(GL_DEPTH_TEST);
      glUseProgram(line_program_);
      set_matrix(line_program_, "view", view);
      set_matrix(line_program_, "projection", proj);
      glUniform2f(glGetUniformLocation(line_program_, "viewport"), o.width / 2.f, o.height / 2.f);
      glUniform1f(glGetUniformLocation(line_program_, "width"), scene.line_width_px / 2);
      upload(scene.lines.data(), scene.lines.size() * sizeof(LineVertex), sizeof(LineVertex),
             offsetof(LineVertex, color), false, vbo_);
      glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(scene.lines.size()));
    }

    if (samples_ > 1) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
      glBlitFramebuffer(0, 0, o.width, o.height, 0, 0, o.width, o.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    Image image(o.width, o.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, o.width, o.height, GL_RGBA, GL_UNSIGNED_BYTE, image.bytes());
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
      throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
    }
    image.flip_rows();
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) image.at(x, y).a = 255;
    }
    return image;
  }

 private:
  void ensure_context(int width, int height) {
    if (!context_) {
      const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                             OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                             OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
      context_ = OSMesaCreateContextAttribs(attribs, nullptr);
      if (!context_) throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context");
    }
    // The default framebuffer is only needed to make the context current: keep it small.
    (void)width;
    (void)height;
    if (default_buffer_.empty()) default_buffer_.assign(16 * 16 * 4, 0);
    if (!OSMesaMakeCurrent(context_, default_buffer_.data(), GL_UNSIGNED_BYTE, 16, 16)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    if (!mesh_program_) {
      mesh_program_ = link({compile(GL_VERTEX_SHADER, kMeshVertex), compile(GL_FRAGMENT_SHADER, kMeshFragment)});
      line_program_ = link({compile(GL_VERTEX_SHADER, kLineVertex), compile(GL_GEOMETRY_SHADER, kLineGeometry),
                            compile(GL_FRAGMENT_SHADER, kLineFragment)});
      glGenVertexArrays(1, &vao_);
      glGenBuffers(1, &vbo_);
      glGenVertexArrays(1, &indexed_vao_);
      glGenBuffers(1, &indexed_vbo_);
      glGenBuffers(1, &ebo_);
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples_);
      max_samples_ = std::max(1, max_samples_);
    }
  }

  void ensure_targets(int width, int height, int samples) {
    if (width == width_ && height == height_ && samples == samples_) return;
    release_targets();
    width_ = width;
    height_ = height;
    samples_ = samples;
    glGenFramebuffers(1, &resolve_fbo_);
    glGenRenderbuffers(1, &resolve_color_);
    glGenRenderbuffers(1, &resolve_depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, resolve_depth_);
    check_complete("resolve");
    if (samples > 1) {
      glGenFramebuffers(1, &ms_fbo_);
      glGenRenderbuffers(1, &ms_color_);
      glGenRenderbuffers(1, &ms_depth_);
      glBindRenderbuffer(GL_RENDERBUFFER, ms_color_);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
      glBindRenderbuffer(GL_RENDERBUFFER, ms_depth_);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
      glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color_);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth_);
      check_complete("multisample");
    }
  }

  static void check_complete(const char* which) {
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error(std::string("the ") + which + " framebuffer is incomplete");
    }
  }

  void release_targets() {
    for (GLuint* f : {&ms_fbo_, &resolve_fbo_}) {
      if (*f) glDeleteFramebuffers(1, f);
      *f = 0;
    }
    for (GLuint* r : {&ms_color_, &ms_depth_, &resolve_color_, &resolve_depth_}) {
      if (*r) glDeleteRenderbuffers(1, r);
      *r = 0;
    }
    width_ = height_ = samples_ = 0;
  }

  void upload(const void* data, size_t bytes, size_t stride, size_t color_offset, bool normals, GLuint vbo) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
    const auto s = static_cast<GLsizei>(stride);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, s, reinterpret_cast<const void*>(0));
    if (normals) {
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, s, reinterpret_cast<const void*>(offsetof(SceneVertex, normal)));
    } else {
      glDisableVertexAttribArray(1);
    }
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, s, reinterpret_cast<const void*>(color_offset));
  }

  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> default_buffer_;
  GLuint mesh_program_ = 0, line_program_ = 0, vao_ = 0, vbo_ = 0;
  GLuint indexed_vao_ = 0, indexed_vbo_ = 0, ebo_ = 0;
  GLuint ms_fbo_ = 0, ms_color_ = 0, ms_depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_color_ = 0, resolve_depth_ = 0;
  int width_ = 0, height_ = 0, samples_ = 0, max_samples_ = 1;
};

}  // namespace

std::unique_ptr<Backend> make_backend() { return std::make_unique<OsmesaBackend>(); }

void tune_allocator_for_rendering() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

}  // namespace snookie::render
