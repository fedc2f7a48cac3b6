// OSMesa context creation and the GL object wrappers; the checks here turn silent GL
// misconfiguration (NULL renderer, failed shader) into one clear RuntimeFailure.
#include "cac/render/gl_context.h"

#include "cac/base/error.h"

namespace cac::render::gl {

namespace {

// GL 3.3 core is what the shaders are written for (#version 330 core); llvmpipe gives 4.5.
constexpr int kGlMajor = 3;
constexpr int kGlMinor = 3;
constexpr int kDepthBits = 24;
constexpr int kStencilBits = 8;  // planar shadows use the stencil to avoid double blending
constexpr int kRgbaBytes = 4;

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? std::string(s) : std::string();
}

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw RuntimeFailure(std::string("shader compile failed: ") + log.c_str());
  }
  return shader;
}

}  // namespace

Context::Context(int width, int height)
    : width_(width),
      height_(height),
      buffer_(static_cast<std::size_t>(width) * height * kRgbaBytes) {
  if (width <= 0 || height <= 0) {
    throw RuntimeFailure("OSMesa context: size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must be positive");
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         kDepthBits,
                         OSMESA_STENCIL_BITS,
                         kStencilBits,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         kGlMajor,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         kGlMinor,
                         0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx_ == nullptr) {
    throw RuntimeFailure("OSMesaCreateContextAttribs failed (no GL 3.3 core profile?)");
  }
  try {
    make_current();
    renderer_ = gl_string(GL_RENDERER);
    version_ = gl_string(GL_VERSION);
    if (renderer_.empty()) {
      throw RuntimeFailure(
          "OSMesa: GL_RENDERER is NULL after OSMesaMakeCurrent (is libGL linked next to "
          "libOSMesa?)");
    }
  } catch (...) {
    OSMesaDestroyContext(ctx_);  // the destructor does not run for a throwing constructor
    throw;
  }
}

Context::~Context() {
  if (ctx_ != nullptr) OSMesaDestroyContext(ctx_);
}

void Context::make_current() {
  if (OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) != GL_TRUE) {
    throw RuntimeFailure("OSMesaMakeCurrent failed for " + std::to_string(width_) + "x" +
                         std::to_string(height_));
  }
}

Buffer make_buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  return Buffer(id);
}

VertexArray make_vertex_array() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  return VertexArray(id);
}

Program::Program(const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);  // flagged for deletion; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[1024] = {};
    glGetProgramInfoLog(id_, sizeof log, nullptr, log);
    glDeleteProgram(id_);
    throw RuntimeFailure(std::string("shader link failed: ") + log);
  }
}

Program::~Program() {
  if (id_ != 0) glDeleteProgram(id_);
}

GLint Program::uniform(const char* name) const {
  const GLint loc = glGetUniformLocation(id_, name);
  if (loc < 0) throw RuntimeFailure(std::string("shader has no active uniform ") + name);
  return loc;
}

MultisampleTarget::MultisampleTarget(int width, int height, int samples)
    : width_(width), height_(height) {
  GLuint ids[2] = {};
  glGenRenderbuffers(2, ids);
  color_ = Renderbuffer(ids[0]);
  depth_stencil_ = Renderbuffer(ids[1]);
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  fbo_ = Framebuffer(fbo);

  glBindRenderbuffer(GL_RENDERBUFFER, color_.get());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil_.get());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_stencil_.get());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RuntimeFailure("multisampled framebuffer incomplete (status " + std::to_string(status) +
                         ", " + std::to_string(samples) + " samples)");
  }
}

void MultisampleTarget::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get()); }

void MultisampleTarget::resolve() const { resolve(0, 0, width_, height_); }

void MultisampleTarget::resolve(int x0, int y0, int x1, int y1) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(x0, y0, x1, y1, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace cac::render::gl
