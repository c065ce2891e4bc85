// A vertex array whose vertex buffer is refilled every frame (debug lines, HUD
// quads); private to gamecam_render.
#pragma once

#include <cstddef>

#include <glad/gl.h>

namespace gamecam::render::detail {

/// One VAO + VBO (+ optional IBO). Describe attributes once with attribute(), then
/// upload() each frame: the buffer is orphaned and refilled. Move-less; needs its
/// context current.
class StreamBuffer {
 public:
  StreamBuffer();
  ~StreamBuffer();
  StreamBuffer(const StreamBuffer&) = delete;
  StreamBuffer& operator=(const StreamBuffer&) = delete;

  /// Float attribute `location` with `components` floats at byte `offset` of a
  /// `stride`-byte vertex.
  void attribute(GLuint location, GLint components, GLsizei stride, std::size_t offset);
  /// Replaces the vertex data.
  void upload(const void* data, std::size_t bytes);
  /// Replaces the 32-bit index data (creates the IBO on first use).
  void uploadIndices(const void* data, std::size_t bytes);
  void bind() const { glBindVertexArray(vao_); }
  /// Forgets the GL objects without deleting them (their context is gone).
  void abandon() { vao_ = vbo_ = ibo_ = 0; }

 private:
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  GLuint ibo_ = 0;
};

}  // namespace gamecam::render::detail
