// StreamBuffer: per-frame vertex data through buffer orphaning.
#include "stream_buffer.h"

namespace gamecam::render::detail {

StreamBuffer::StreamBuffer() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
}

StreamBuffer::~StreamBuffer() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ibo_) glDeleteBuffers(1, &ibo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void StreamBuffer::attribute(GLuint location, GLint components, GLsizei stride,
                             std::size_t offset) {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offset));
  glBindVertexArray(0);
}

void StreamBuffer::upload(const void* data, std::size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
}

void StreamBuffer::uploadIndices(const void* data, std::size_t bytes) {
  glBindVertexArray(vao_);
  if (!ibo_) glGenBuffers(1, &ibo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
  glBindVertexArray(0);
}

}  // namespace gamecam::render::detail
