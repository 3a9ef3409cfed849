#include "gl_api.hpp"

namespace toyrun {

Result<GlApi> GlApi::load(const GlContext& context) {
  GlApi api;
  api.is_es = context.is_es();
#define TOYRUN_GL_LOAD(type, name)                                                         \
  api.name = reinterpret_cast<type>(context.get_proc_address("gl" #name));                 \
  if (api.name == nullptr) {                                                               \
    return make_error(ErrorKind::kRender, "GL function gl" #name " is missing from the " + \
                                              context.backend_name() + " context");        \
  }
  TOYRUN_GL_FUNCTIONS(TOYRUN_GL_LOAD)
#undef TOYRUN_GL_LOAD
  return api;
}

GlHandle make_texture(const GlApi& gl) {
  GLuint id = 0;
  gl.GenTextures(1, &id);
  return GlHandle(&gl, id, [](const GlApi& g, GLuint i) { g.DeleteTextures(1, &i); });
}
GlHandle make_framebuffer(const GlApi& gl) {
  GLuint id = 0;
  gl.GenFramebuffers(1, &id);
  return GlHandle(&gl, id, [](const GlApi& g, GLuint i) { g.DeleteFramebuffers(1, &i); });
}
GlHandle make_buffer(const GlApi& gl) {
  GLuint id = 0;
  gl.GenBuffers(1, &id);
  return GlHandle(&gl, id, [](const GlApi& g, GLuint i) { g.DeleteBuffers(1, &i); });
}
GlHandle make_vertex_array(const GlApi& gl) {
  GLuint id = 0;
  gl.GenVertexArrays(1, &id);
  return GlHandle(&gl, id, [](const GlApi& g, GLuint i) { g.DeleteVertexArrays(1, &i); });
}
GlHandle make_shader(const GlApi& gl, GLenum type) {
  return GlHandle(&gl, gl.CreateShader(type), [](const GlApi& g, GLuint i) { g.DeleteShader(i); });
}
GlHandle make_program(const GlApi& gl) {
  return GlHandle(&gl, gl.CreateProgram(), [](const GlApi& g, GLuint i) { g.DeleteProgram(i); });
}

GlHandle make_sampler(const GlApi& gl) {
  GLuint id = 0;
  gl.GenSamplers(1, &id);
  return GlHandle(&gl, id, [](const GlApi& g, GLuint i) { g.DeleteSamplers(1, &i); });
}

}  // namespace toyrun
