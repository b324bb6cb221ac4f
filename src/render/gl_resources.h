#pragma once
// Owning handles for GL objects and the shader programs built from embedded sources.

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/gl_api.h"

namespace gyrophase::render {

// A GL name with its deleter; movable, not copyable.
class GlName {
 public:
  using Deleter = void (*)(const GlApi&, GLuint);
  GlName() = default;
  GlName(const GlApi* gl, GLuint name, Deleter deleter) : gl_(gl), name_(name), deleter_(deleter) {}
  GlName(GlName&& other) noexcept { *this = std::move(other); }
  GlName& operator=(GlName&& other) noexcept {
    std::swap(gl_, other.gl_);
    std::swap(name_, other.name_);
    std::swap(deleter_, other.deleter_);
    return *this;
  }
  ~GlName() {
    if (name_ != 0) deleter_(*gl_, name_);
  }
  GLuint get() const { return name_; }

 private:
  const GlApi* gl_ = nullptr;
  GLuint name_ = 0;
  Deleter deleter_ = nullptr;
};

GlName MakeTexture(const GlApi& gl);
GlName MakeRenderbuffer(const GlApi& gl);
GlName MakeFramebuffer(const GlApi& gl);
GlName MakeBuffer(const GlApi& gl);
GlName MakeVertexArray(const GlApi& gl);

// A linked program from embedded shader files (shaders/*.glsl); each stage's source is
// "#version 330 core", common.glsl, then the stage's file. Throws std::runtime_error with the
// compiler's log.
class Program {
 public:
  Program(const GlApi& gl, std::string_view vertex, std::string_view geometry,
          std::string_view fragment);
  void Use() const { gl_->UseProgram(program_.get()); }
  GLint Uniform(const char* name) const { return gl_->GetUniformLocation(program_.get(), name); }

 private:
  const GlApi* gl_;
  GlName program_;
};

}  // namespace gyrophase::render
