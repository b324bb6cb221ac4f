#include "render/gl_resources.h"

#include <stdexcept>

#include "embedded/gyrophase_shaders.h"

namespace gyrophase::render {

GlName MakeTexture(const GlApi& gl) {
  GLuint name = 0;
  gl.GenTextures(1, &name);
  return {&gl, name, [](const GlApi& api, GLuint n) { api.DeleteTextures(1, &n); }};
}

GlName MakeRenderbuffer(const GlApi& gl) {
  GLuint name = 0;
  gl.GenRenderbuffers(1, &name);
  return {&gl, name, [](const GlApi& api, GLuint n) { api.DeleteRenderbuffers(1, &n); }};
}

GlName MakeFramebuffer(const GlApi& gl) {
  GLuint name = 0;
  gl.GenFramebuffers(1, &name);
  return {&gl, name, [](const GlApi& api, GLuint n) { api.DeleteFramebuffers(1, &n); }};
}

GlName MakeBuffer(const GlApi& gl) {
  GLuint name = 0;
  gl.GenBuffers(1, &name);
  return {&gl, name, [](const GlApi& api, GLuint n) { api.DeleteBuffers(1, &n); }};
}

GlName MakeVertexArray(const GlApi& gl) {
  GLuint name = 0;
  gl.GenVertexArrays(1, &name);
  return {&gl, name, [](const GlApi& api, GLuint n) { api.DeleteVertexArrays(1, &n); }};
}

namespace {

std::string_view Source(std::string_view file) {
  const std::string_view text = gyrophase_shaders::Find(file);
  if (text.empty()) throw std::logic_error("shader " + std::string(file) + " is not embedded");
  return text;
}

GlName Compile(const GlApi& gl, GLenum stage, std::string_view file) {
  GlName shader(&gl, gl.CreateShader(stage),
                [](const GlApi& api, GLuint n) { api.DeleteShader(n); });
  const std::string text = "#version 330 core\n" + std::string(Source("common.glsl")) +
                           "\n#line 1\n" + std::string(Source(file));
  const char* sources[] = {text.c_str()};
  gl.ShaderSource(shader.get(), 1, sources, nullptr);
  gl.CompileShader(shader.get());
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log(4096, '\0');
    GLsizei length = 0;
    gl.GetShaderInfoLog(shader.get(), static_cast<GLsizei>(log.size()), &length, log.data());
    log.resize(static_cast<std::size_t>(length));
    throw std::runtime_error("shader " + std::string(file) + " does not compile: " + log);
  }
  return shader;
}

}  // namespace

Program::Program(const GlApi& gl, std::string_view vertex, std::string_view geometry,
                 std::string_view fragment)
    : gl_(&gl),
      program_(&gl, gl.CreateProgram(), [](const GlApi& api, GLuint n) { api.DeleteProgram(n); }) {
  std::vector<GlName> shaders;
  shaders.push_back(Compile(gl, GL_VERTEX_SHADER, vertex));
  if (!geometry.empty()) shaders.push_back(Compile(gl, GL_GEOMETRY_SHADER, geometry));
  shaders.push_back(Compile(gl, GL_FRAGMENT_SHADER, fragment));
  for (const GlName& shader : shaders) gl.AttachShader(program_.get(), shader.get());
  gl.LinkProgram(program_.get());
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program_.get(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log(4096, '\0');
    GLsizei length = 0;
    gl.GetProgramInfoLog(program_.get(), static_cast<GLsizei>(log.size()), &length, log.data());
    log.resize(static_cast<std::size_t>(length));
    throw std::runtime_error("shader program " + std::string(vertex) + " does not link: " + log);
  }
}

}  // namespace gyrophase::render
