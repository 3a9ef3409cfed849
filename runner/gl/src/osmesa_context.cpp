// OSMesa, loaded with dlopen: its library links LLVM and costs start-up time, so a process that
// uses EGL never loads it, and a machine without it gets a message naming the package.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>

#include "contexts.hpp"

namespace toyrun {
namespace {

using CreateAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using DestroyFn = void (*)(OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcFn = OSMESAproc (*)(const char*);

struct OsmesaLib {
  CreateAttribsFn create = nullptr;
  DestroyFn destroy = nullptr;
  MakeCurrentFn make_current = nullptr;
  GetProcFn get_proc = nullptr;
};

class OsmesaGlContext final : public GlContext {
 public:
  OsmesaGlContext(OsmesaLib lib, OSMesaContext context) : lib_(lib), context_(context) {}
  ~OsmesaGlContext() override { lib_.destroy(context_); }
  Status make_current() override {
    // The core renders into its own framebuffer; the context's buffer is a 1x1 placeholder.
    if (lib_.make_current(context_, placeholder_.data(), GL_UNSIGNED_BYTE, 1, 1) != GL_TRUE) {
      return make_error(ErrorKind::kRender, "OSMesaMakeCurrent failed");
    }
    return {};
  }
  void* get_proc_address(const char* name) const override {
    return reinterpret_cast<void*>(lib_.get_proc(name));
  }
  bool is_es() const override { return false; }
  std::string backend_name() const override { return "osmesa"; }

 private:
  OsmesaLib lib_;
  OSMesaContext context_;
  std::array<unsigned char, 4> placeholder_{};
};

}  // namespace

Result<std::unique_ptr<GlContext>> create_osmesa_context(const ContextOptions&) {
  void* handle = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) handle = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    return make_error(ErrorKind::kRender,
                      std::string("OSMesa backend: cannot load libOSMesa.so.8 (install "
                                  "libosmesa6): ") +
                          dlerror());
  }
  OsmesaLib lib;
  lib.create = reinterpret_cast<CreateAttribsFn>(dlsym(handle, "OSMesaCreateContextAttribs"));
  lib.destroy = reinterpret_cast<DestroyFn>(dlsym(handle, "OSMesaDestroyContext"));
  lib.make_current = reinterpret_cast<MakeCurrentFn>(dlsym(handle, "OSMesaMakeCurrent"));
  lib.get_proc = reinterpret_cast<GetProcFn>(dlsym(handle, "OSMesaGetProcAddress"));
  if (!lib.create || !lib.destroy || !lib.make_current || !lib.get_proc) {
    return make_error(ErrorKind::kRender,
                      "OSMesa backend: libOSMesa lacks OSMesaCreateContextAttribs (Mesa >= 11.2)");
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext context = lib.create(attribs, nullptr);
  if (context == nullptr) {
    return make_error(ErrorKind::kRender,
                      "OSMesa backend: cannot create an OpenGL 3.3 core context");
  }
  auto ctx = std::make_unique<OsmesaGlContext>(lib, context);
  if (Status s = ctx->make_current(); !s) return std::move(s).error();
  return std::unique_ptr<GlContext>(std::move(ctx));
}

}  // namespace toyrun
