// A linked GLSL program built from vertex, optional geometry and fragment sources
// (private to gamecam_render).
#pragma once

#include <string>

#include <glad/gl.h>

namespace gamecam::render::detail {

/// Owns one GL program object. Move-only; needs its context current.
class ShaderProgram {
 public:
  ShaderProgram() = default;
  /// Compiles and links; throws BackendError with the GLSL log, naming `name`.
  ShaderProgram(const std::string& name, const char* vertex, const char* geometry,
                const char* fragment);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& o) noexcept;
  ShaderProgram& operator=(ShaderProgram&& o) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(id_); }
  GLuint id() const { return id_; }
  /// Forgets the program without deleting it (its context is gone already).
  void abandon() { id_ = 0; }
  /// The uniform's location, -1 when the linker removed it.
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace gamecam::render::detail
