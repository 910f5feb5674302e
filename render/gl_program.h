// Small RAII helpers over GL objects used by the renderer (and the benchmark's probes).
#pragma once

#include <string>

#include "render/gl.h"

namespace rockfrac::render {

// A linked vertex + fragment program. Throws std::runtime_error with the GLSL log of the
// stage that failed, naming it by `label`.
class GlProgram {
 public:
  GlProgram(const std::string& label, const char* vertex_source, const char* fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  GLuint id() const { return id_; }
  GLint uniform(const char* name) const;  // -1 when the program has no such active uniform

 private:
  GLuint id_ = 0;
};

// A 2D texture with nearest filtering (only ever read with texelFetch).
class GlTexture {
 public:
  GlTexture(GLenum internal_format, int width, int height);
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;

  // Replaces the whole image; rows bottom-up, tightly packed.
  void upload(GLenum format, GLenum type, const void* pixels);
  void bind(int unit) const;

 private:
  GLuint id_ = 0;
  int width_, height_;
};

// Throws std::runtime_error naming `where` if glGetError() reports an error.
void check_gl(const char* where);

}  // namespace rockfrac::render
