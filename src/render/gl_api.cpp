#include "render/gl_api.h"

#include <cstdio>
#include <stdexcept>

namespace gyrophase::render {

GlApi::GlApi(const RenderContext& context) {
#define GYROPHASE_GL_LOAD(type, name)                                                   \
  name = reinterpret_cast<type>(context.GetProcAddress("gl" #name));                    \
  if (name == nullptr) {                                                                \
    throw BackendUnavailable(std::string("the ") + BackendName(context.backend()) +     \
                             " context lacks gl" #name " (OpenGL 3.3 core is needed)"); \
  }
  GYROPHASE_GL_FUNCTIONS(GYROPHASE_GL_LOAD)
#undef GYROPHASE_GL_LOAD
}

void GlApi::Check(const char* where) const {
  const GLenum error = GetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", error);
    throw std::runtime_error(std::string("GL error ") + code + " after " + where);
  }
}

std::string GlApi::String(GLenum name) const {
  const GLubyte* text = GetString(name);
  return text == nullptr ? std::string() : reinterpret_cast<const char*>(text);
}

GLint GlApi::Integer(GLenum name) const {
  GLint value = 0;
  GetIntegerv(name, &value);
  return value;
}

}  // namespace gyrophase::render
