// RAII wrappers around the OSMesa context and the GL objects the renderer owns (internal to
// render/: includes GL). Every wrapper deletes its object in its destructor and is move-only.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cac/render/gl.h"

namespace cac::render::gl {

// An OSMesa core-profile context drawing into its own RGBA8 buffer (bottom row first).
class Context {
 public:
  // Requests GL 3.3 core with depth and stencil. Throws RuntimeFailure if OSMesa cannot
  // create the context or GL_RENDERER is NULL after making it current (e.g. libGL linked).
  Context(int width, int height);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Makes this context current on the calling thread with its buffer bound.
  void make_current();

  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA8, width*height*4 bytes, row 0 = bottom of the picture. Valid after glFinish.
  const std::vector<unsigned char>& buffer() const { return buffer_; }
  const std::string& renderer_name() const { return renderer_; }
  const std::string& version() const { return version_; }

 private:
  OSMesaContext ctx_ = nullptr;
  int width_;
  int height_;
  std::vector<unsigned char> buffer_;
  std::string renderer_;
  std::string version_;
};

// Move-only owner of one GL name; Deleter is called as Deleter(1, &name).
template <void (*Deleter)(GLsizei, const GLuint*)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  GLuint get() const { return id_; }
  void reset() {
    if (id_ != 0) Deleter(1, &id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

inline void delete_buffers(GLsizei n, const GLuint* ids) { glDeleteBuffers(n, ids); }
inline void delete_vertex_arrays(GLsizei n, const GLuint* ids) { glDeleteVertexArrays(n, ids); }
inline void delete_framebuffers(GLsizei n, const GLuint* ids) { glDeleteFramebuffers(n, ids); }
inline void delete_renderbuffers(GLsizei n, const GLuint* ids) { glDeleteRenderbuffers(n, ids); }

using Buffer = Handle<delete_buffers>;
using VertexArray = Handle<delete_vertex_arrays>;
using Framebuffer = Handle<delete_framebuffers>;
using Renderbuffer = Handle<delete_renderbuffers>;

Buffer make_buffer();
VertexArray make_vertex_array();

// A linked shader program. Throws RuntimeFailure with the compiler log on error.
class Program {
 public:
  Program(const char* vertex_source, const char* fragment_source);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  GLuint get() const { return id_; }
  // Location of a uniform; throws RuntimeFailure if the shader has no such active uniform,
  // so a typo fails loudly at start-up rather than drawing silently wrong.
  GLint uniform(const char* name) const;

 private:
  GLuint id_ = 0;
};

// An off-screen multisampled colour + depth/stencil target, resolved into FBO 0 by blit.
class MultisampleTarget {
 public:
  MultisampleTarget(int width, int height, int samples);
  void bind() const;
  // Resolves the samples into the default framebuffer (the OSMesa buffer).
  void resolve() const;
  // The same for the pixels x0 <= x < x1, y0 <= y < y1 only (window coordinates, bottom-up).
  void resolve(int x0, int y0, int x1, int y1) const;

 private:
  int width_;
  int height_;
  Framebuffer fbo_;
  Renderbuffer color_;
  Renderbuffer depth_stencil_;
};

}  // namespace cac::render::gl
