#include "render/framebuffers.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "model/error.h"

namespace gyrophase::render {
namespace {

// `texture` (nearest filtering) as `framebuffer`'s `attachment`, width × height of
// `internal_format`; leaves the framebuffer bound as GL_FRAMEBUFFER.
void AttachTexture(const GlApi& gl, const GlName& framebuffer, const GlName& texture,
                   GLenum internal_format, GLenum format, GLenum type, GLenum attachment, int width,
                   int height) {
  gl.BindTexture(GL_TEXTURE_2D, texture.get());
  gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), width, height, 0, format,
                type, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture.get(), 0);
}

}  // namespace

MultisampledTarget MakeMultisampled(const GlApi& gl, int samples, int width, int height) {
  const bool texture = samples > 1;
  MultisampledTarget target{MakeFramebuffer(gl), texture ? MakeTexture(gl) : MakeRenderbuffer(gl),
                            MakeRenderbuffer(gl), texture, 1};
  gl.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.get());
  const GLsizei storage_samples = samples > 1 ? samples : 0;
  if (texture) {
    gl.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, target.color.get());
    gl.TexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                            target.color.get(), 0);
  } else {
    gl.BindRenderbuffer(GL_RENDERBUFFER, target.color.get());
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               target.color.get());
  }
  gl.BindRenderbuffer(GL_RENDERBUFFER, target.depth_stencil.get());
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, storage_samples, GL_DEPTH24_STENCIL8, width,
                                    height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                             target.depth_stencil.get());
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE)
    target.samples = std::max(1, gl.Integer(GL_SAMPLES));
  return target;
}

void RequireComplete(const GlApi& gl, const GlName& framebuffer, const char* what) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string("the ") + what + " framebuffer is incomplete");
  }
}

Framebuffers MakeFramebuffers(const GlApi& gl, const FramebufferLayout& layout) {
  const PixelSize page = layout.page;
  const int factor = layout.factor, samples = layout.samples;
  const int width = layout.target_width(), height = layout.target_height();
  const int rows = layout.band_rows;
  GLint viewport[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  const GLint max_size = std::min({gl.Integer(GL_MAX_RENDERBUFFER_SIZE),
                                   gl.Integer(GL_MAX_TEXTURE_SIZE), viewport[0], viewport[1]});
  if (width > max_size || height > max_size) {
    std::ostringstream message;
    message << "a render target of " << width << " x " << height << " px (page " << page.width
            << " x " << page.height << " px, supersample " << factor << ") exceeds the GL limit of "
            << max_size << " px per side; lower the size or dpi";
    throw InputError(message.str());
  }
  Framebuffers buffers;
  buffers.layout = layout;
  buffers.layout.static_layer = false;
  buffers.msaa = MakeMultisampled(gl, samples, width, rows);
  RequireComplete(gl, buffers.msaa.framebuffer, "multisampled");

  buffers.occluder = MakeFramebuffer(gl);
  buffers.occluder_depth = MakeTexture(gl);
  AttachTexture(gl, buffers.occluder, buffers.occluder_depth, GL_DEPTH_COMPONENT32F,
                GL_DEPTH_COMPONENT, GL_FLOAT, GL_DEPTH_ATTACHMENT, layout.occluder ? width : 1,
                layout.occluder ? height : 1);
  gl.DrawBuffer(GL_NONE);
  gl.ReadBuffer(GL_NONE);
  RequireComplete(gl, buffers.occluder, "occluder depth");

  buffers.resolved = MakeFramebuffer(gl);
  buffers.resolved_color = MakeTexture(gl);
  AttachTexture(gl, buffers.resolved, buffers.resolved_color, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE,
                GL_COLOR_ATTACHMENT0, width, rows);
  RequireComplete(gl, buffers.resolved, "resolve");
  if (factor > 1) {
    buffers.reduced = MakeFramebuffer(gl);
    buffers.reduced_color = MakeTexture(gl);
    AttachTexture(gl, buffers.reduced, buffers.reduced_color, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE,
                  GL_COLOR_ATTACHMENT0, page.width, rows / factor);
    RequireComplete(gl, buffers.reduced, "down-sampling");
  }
  gl.Check("creating the framebuffers");
  return buffers;
}

}  // namespace gyrophase::render
