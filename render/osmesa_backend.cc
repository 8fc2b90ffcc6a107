// The OSMesa backend: an offscreen OpenGL 3.3 core context (llvmpipe), a multisampled
// framebuffer resolved with glBlitFramebuffer, and glReadPixels. The only file that includes GL.
//
// Where a frame's time goes on llvmpipe (docs/rendering.md has the figures): rasterizing
// triangles into the 4x multisampled target, then the resolve. Hence: back faces of closed
// surfaces are culled; geometry shared through Scene::base stays in GPU buffers; and the image
// is rendered top row first with alpha kept at 1, so that reading it back is one copy.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <malloc.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <memory>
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

// Vertex attributes as the shaders number them.
void set_attributes(bool triangles) {
  const auto stride = static_cast<GLsizei>(triangles ? sizeof(SceneVertex) : sizeof(LineVertex));
  const size_t color = triangles ? offsetof(SceneVertex, color) : offsetof(LineVertex, color);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(0));
  if (triangles) {
    glEnableVertexAttribArray(1);
    const size_t normal = offsetof(SceneVertex, normal);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(normal));
  }
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                        reinterpret_cast<const void*>(color));
}

template <class T>
void buffer_data(GLenum target, const std::vector<T>& a, const std::vector<T>& b, GLenum usage) {
  const size_t na = a.size() * sizeof(T), nb = b.size() * sizeof(T);
  glBufferData(target, static_cast<GLsizeiptr>(na + nb), nullptr, usage);
  if (na) glBufferSubData(target, 0, static_cast<GLsizeiptr>(na), a.data());
  if (nb) glBufferSubData(target, static_cast<GLintptr>(na), static_cast<GLsizeiptr>(nb), b.data());
}

// One scene's own geometry in GPU buffers: triangles closed then open, indexed vertices with
// their indices closed then open, lines.
class GpuGeometry {
 public:
  GpuGeometry() {
    glGenVertexArrays(3, vao_);
    glGenBuffers(4, buffer_);
    glBindVertexArray(vao_[0]);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_[0]);
    set_attributes(true);
    glBindVertexArray(vao_[1]);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_[1]);
    set_attributes(true);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer_[2]);  // recorded in the vertex array
    glBindVertexArray(vao_[2]);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_[3]);
    set_attributes(false);
    glBindVertexArray(0);
  }
  ~GpuGeometry() {
    glDeleteVertexArrays(3, vao_);
    glDeleteBuffers(4, buffer_);
  }
  GpuGeometry(const GpuGeometry&) = delete;
  GpuGeometry& operator=(const GpuGeometry&) = delete;

  // GL_STREAM_DRAW for what changes every frame, GL_STATIC_DRAW for what stays.
  void upload(const Scene& s, GLenum usage) {
    closed_ = s.triangles.size();
    open_ = s.open_triangles.size();
    closed_indices_ = s.indices.size();
    open_indices_ = s.open_indices.size();
    lines_ = s.lines.size();
    if (closed_ + open_) {
      glBindBuffer(GL_ARRAY_BUFFER, buffer_[0]);
      buffer_data(GL_ARRAY_BUFFER, s.triangles, s.open_triangles, usage);
    }
    if (closed_indices_ + open_indices_) {
      glBindBuffer(GL_ARRAY_BUFFER, buffer_[1]);
      buffer_data(GL_ARRAY_BUFFER, s.indexed_vertices, {}, usage);
      glBindVertexArray(vao_[1]);
      buffer_data(GL_ELEMENT_ARRAY_BUFFER, s.indices, s.open_indices, usage);
      glBindVertexArray(0);
    }
    if (lines_) {
      glBindBuffer(GL_ARRAY_BUFFER, buffer_[3]);
      buffer_data(GL_ARRAY_BUFFER, s.lines, {}, usage);
    }
  }

  // With the mesh program in use: closed surfaces one-sided, open ones two-sided.
  void draw_triangles() const {
    if (closed_ + open_) {
      glBindVertexArray(vao_[0]);
      if (closed_) {
        glEnable(GL_CULL_FACE);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(closed_));
      }
      if (open_) {
        glDisable(GL_CULL_FACE);
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(closed_), static_cast<GLsizei>(open_));
      }
    }
    if (closed_indices_ + open_indices_) {
      glBindVertexArray(vao_[1]);
      if (closed_indices_) {
        glEnable(GL_CULL_FACE);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(closed_indices_), GL_UNSIGNED_INT,
                       nullptr);
      }
      if (open_indices_) {
        glDisable(GL_CULL_FACE);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(open_indices_), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(closed_indices_ * sizeof(std::uint32_t)));
      }
    }
  }

  // With the line program in use.
  void draw_lines() const {
    if (!lines_) return;
    glBindVertexArray(vao_[2]);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines_));
  }

 private:
  GLuint vao_[3] = {}, buffer_[4] = {};
  size_t closed_ = 0, open_ = 0, closed_indices_ = 0, open_indices_ = 0, lines_ = 0;
};

class OsmesaBackend final : public Backend {
 public:
  ~OsmesaBackend() override {
    if (context_) {
      // The buffers and targets belong to this context: make it current to delete them.
      OSMesaMakeCurrent(context_, default_buffer_.data(), GL_UNSIGNED_BYTE, 16, 16);
      resident_.clear();
      moving_.reset();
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
    ensure_context();
    ensure_targets(o.width, o.height, std::clamp(o.samples, 1, max_samples_));

    // The layers: the shared bases (kept in GPU buffers), then this scene's own geometry.
    std::vector<const GpuGeometry*> layers;
    for (const Scene* s = &scene; s->base; s = s->base.get()) layers.push_back(&resident(s->base));
    std::reverse(layers.begin(), layers.end());
    moving_->upload(scene, GL_STREAM_DRAW);
    layers.push_back(moving_.get());

    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? ms_fbo_ : resolve_fbo_);
    glViewport(0, 0, o.width, o.height);
    const Rgba bg = scene.background;
    glClearColor(bg.r / 255.f, bg.g / 255.f, bg.b / 255.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Alpha stays at the clear value 1: the image needs no pass to make it opaque.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);

    const Eigen::Matrix4d view = camera.view();
    const Eigen::Matrix4d proj = camera.projection(static_cast<double>(o.width) / o.height);

    glUseProgram(mesh_program_);
    set_matrix(mesh_program_, "view", view);
    set_matrix(mesh_program_, "projection", proj);
    glUniform3f(glGetUniformLocation(mesh_program_, "fog_color"), bg.r / 255.f, bg.g / 255.f,
                bg.b / 255.f);
    glUniform1f(glGetUniformLocation(mesh_program_, "fog_density"),
                scene.fog && !camera.orthographic ? 0.035f : 0.f);
    for (const GpuGeometry* g : layers) g->draw_triangles();

    glDisable(GL_CULL_FACE);
    if (scene.lines_on_top) glDisable(GL_DEPTH_TEST);
    glUseProgram(line_program_);
    set_matrix(line_program_, "view", view);
    set_matrix(line_program_, "projection", proj);
    glUniform2f(glGetUniformLocation(line_program_, "viewport"), o.width / 2.f, o.height / 2.f);
    glUniform1f(glGetUniformLocation(line_program_, "width"), scene.line_width_px / 2);
    for (const GpuGeometry* g : layers) g->draw_lines();
    glBindVertexArray(0);

    if (samples_ > 1) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
      glBlitFramebuffer(0, 0, o.width, o.height, 0, 0, o.width, o.height, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
    Image image(o.width, o.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, o.width, o.height, GL_RGBA, GL_UNSIGNED_BYTE, image.bytes());
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
      throw std::runtime_error("OpenGL error " + std::to_string(e) + " while rendering");
    }
    if (!top_row_first_) image.flip_rows();
    return image;
  }

 private:
  // The GPU copy of a shared base, uploaded when it is first drawn. The few most recent bases
  // are kept (a video's static scene, an image's three views); holding the pointer keeps the
  // scene alive, so its address cannot come back as another scene.
  const GpuGeometry& resident(const std::shared_ptr<const Scene>& base) {
    auto it = std::find_if(resident_.begin(), resident_.end(),
                           [&](const Resident& r) { return r.scene == base; });
    if (it == resident_.end()) {
      if (resident_.size() >= kResidentScenes) resident_.erase(resident_.begin());
      resident_.push_back({base, std::make_unique<GpuGeometry>()});
      resident_.back().gpu->upload(*base, GL_STATIC_DRAW);
      return *resident_.back().gpu;
    }
    return *it->gpu;
  }

  void ensure_context() {
    if (!context_) {
      const int attribs[] = {OSMESA_FORMAT,
                             OSMESA_RGBA,
                             OSMESA_DEPTH_BITS,
                             24,
                             OSMESA_PROFILE,
                             OSMESA_CORE_PROFILE,
                             OSMESA_CONTEXT_MAJOR_VERSION,
                             3,
                             OSMESA_CONTEXT_MINOR_VERSION,
                             3,
                             0};
      context_ = OSMesaCreateContextAttribs(attribs, nullptr);
      if (!context_) throw std::runtime_error("OSMesa cannot create an OpenGL 3.3 core context");
    }
    // The default framebuffer is only needed to make the context current: keep it small.
    if (default_buffer_.empty()) default_buffer_.assign(16 * 16 * 4, 0);
    if (!OSMesaMakeCurrent(context_, default_buffer_.data(), GL_UNSIGNED_BYTE, 16, 16)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    if (!mesh_program_) {
      mesh_program_ = link(
          {compile(GL_VERTEX_SHADER, kMeshVertex), compile(GL_FRAGMENT_SHADER, kMeshFragment)});
      line_program_ =
          link({compile(GL_VERTEX_SHADER, kLineVertex), compile(GL_GEOMETRY_SHADER, kLineGeometry),
                compile(GL_FRAGMENT_SHADER, kLineFragment)});
      moving_ = std::make_unique<GpuGeometry>();
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples_);
      max_samples_ = std::max(1, max_samples_);
      // GL puts row 0 at the bottom; with clip control (GL 4.5, which Mesa's core profile has)
      // the first row rendered is the top one, as Image wants, and no flip is needed. Facing
      // follows the flip, so counter-clockwise stays front.
      GLint major = 0, minor = 0;
      glGetIntegerv(GL_MAJOR_VERSION, &major);
      glGetIntegerv(GL_MINOR_VERSION, &minor);
      // libOSMesa does not export this entry point: look it up.
      const auto clip_control =
          reinterpret_cast<PFNGLCLIPCONTROLPROC>(OSMesaGetProcAddress("glClipControl"));
      if (clip_control && (major > 4 || (major == 4 && minor >= 5))) {
        clip_control(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
        top_row_first_ = glGetError() == GL_NO_ERROR;
      }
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
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, resolve_depth_);
    check_complete("resolve");
    if (samples > 1) {
      glGenFramebuffers(1, &ms_fbo_);
      glGenRenderbuffers(1, &ms_color_);
      glGenRenderbuffers(1, &ms_depth_);
      glBindRenderbuffer(GL_RENDERBUFFER, ms_color_);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
      glBindRenderbuffer(GL_RENDERBUFFER, ms_depth_);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width,
                                       height);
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

  static constexpr size_t kResidentScenes = 4;
  struct Resident {
    std::shared_ptr<const Scene> scene;
    std::unique_ptr<GpuGeometry> gpu;
  };

  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> default_buffer_;
  GLuint mesh_program_ = 0, line_program_ = 0;
  std::unique_ptr<GpuGeometry> moving_;  // the drawn scene's own geometry, streamed each frame
  std::vector<Resident> resident_;       // oldest first
  bool top_row_first_ = false;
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
