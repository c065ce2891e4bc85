// ShaderProgram: compile, link and report GLSL errors by program and stage.
#include "shader_program.h"

#include <utility>
#include <vector>

#include <gamecam/render/backend.h>

namespace gamecam::render::detail {
namespace {

std::string shaderLog(GLuint shader) {
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
  glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

GLuint compile(const std::string& name, GLenum stage, const char* source) {
  const GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = GL_FALSE;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = shaderLog(s);
    glDeleteShader(s);
    const char* what = stage == GL_VERTEX_SHADER     ? "vertex"
                       : stage == GL_GEOMETRY_SHADER ? "geometry"
                                                     : "fragment";
    throw BackendError("GLSL " + std::string(what) + " shader of '" + name +
                       "' does not compile:\n" + log);
  }
  return s;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& name, const char* vertex, const char* geometry,
                             const char* fragment) {
  GLuint stages[3] = {0, 0, 0};
  int n = 0;
  try {
    stages[n++] = compile(name, GL_VERTEX_SHADER, vertex);
    if (geometry) stages[n++] = compile(name, GL_GEOMETRY_SHADER, geometry);
    stages[n++] = compile(name, GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    for (int i = 0; i < n; ++i) glDeleteShader(stages[i]);
    throw;
  }
  id_ = glCreateProgram();
  for (int i = 0; i < n; ++i) glAttachShader(id_, stages[i]);
  glLinkProgram(id_);
  for (int i = 0; i < n; ++i) {
    glDetachShader(id_, stages[i]);
    glDeleteShader(stages[i]);
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<std::size_t>(len > 1 ? len : 1), '\0');
    glGetProgramInfoLog(id_, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(id_);
    id_ = 0;
    throw BackendError("GLSL program '" + name + "' does not link:\n" + std::string(log.data()));
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& o) noexcept : id_(std::exchange(o.id_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteProgram(id_);
    id_ = std::exchange(o.id_, 0);
  }
  return *this;
}

}  // namespace gamecam::render::detail
