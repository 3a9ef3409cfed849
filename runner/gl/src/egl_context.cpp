// EGL, loaded with dlopen so that a machine without libEGL gets a message instead of a loader
// failure, and so that nothing here links GL: functions come from eglGetProcAddress.
#include <dlfcn.h>

#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <vector>

#include "contexts.hpp"

namespace toyrun {
namespace {

struct EglLib {
  void* handle = nullptr;
  PFNEGLGETPROCADDRESSPROC get_proc = nullptr;
  PFNEGLGETPLATFORMDISPLAYPROC get_platform_display = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLTERMINATEPROC terminate = nullptr;
  PFNEGLQUERYSTRINGPROC query_string = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string = nullptr;
};

template <typename F>
bool load(EglLib& lib, F& fn, const char* name) {
  fn = reinterpret_cast<F>(dlsym(lib.handle, name));
  if (fn == nullptr && lib.get_proc != nullptr) fn = reinterpret_cast<F>(lib.get_proc(name));
  return fn != nullptr;
}

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(e);
  }
}

bool has_ext(const char* list, const char* name) {
  if (list == nullptr) return false;
  size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext(EglLib lib, EGLDisplay display, EGLContext context, std::string name)
      : lib_(lib), display_(display), context_(context), name_(std::move(name)) {}
  ~EglContext() override {
    lib_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    lib_.destroy_context(display_, context_);
    lib_.terminate(display_);
    // The library stays loaded: Mesa registers handlers that outlive the context.
  }
  Status make_current() override {
    if (lib_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
      return make_error(ErrorKind::kRender,
                        "eglMakeCurrent failed: " + egl_error_name(lib_.get_error()));
    }
    return {};
  }
  void* get_proc_address(const char* name) const override {
    return reinterpret_cast<void*>(lib_.get_proc(name));
  }
  bool is_es() const override { return true; }
  std::string backend_name() const override { return name_; }

 private:
  EglLib lib_;
  EGLDisplay display_;
  EGLContext context_;
  std::string name_;
};

// A hardware device (one with a DRM node that is not Mesa's software device), if any.
EGLDisplay open_device_display(const EglLib& lib) {
  if (lib.query_devices == nullptr || lib.query_device_string == nullptr) return EGL_NO_DISPLAY;
  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (lib.query_devices(16, devices, &count) != EGL_TRUE) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < count; ++i) {
    const char* exts = lib.query_device_string(devices[i], EGL_EXTENSIONS);
    if (has_ext(exts, "EGL_MESA_device_software")) continue;
    if (!has_ext(exts, "EGL_EXT_device_drm") && !has_ext(exts, "EGL_NV_device_cuda")) continue;
    EGLDisplay d = lib.get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (d != EGL_NO_DISPLAY) return d;
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

Result<std::unique_ptr<GlContext>> create_egl_context(const ContextOptions& options) {
  EglLib lib;
  lib.handle = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
  if (lib.handle == nullptr) {
    return make_error(ErrorKind::kRender,
                      std::string("EGL backend: cannot load libEGL.so.1 (install libegl1 and "
                                  "libegl-mesa0): ") +
                          dlerror());
  }
  lib.get_proc = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(dlsym(lib.handle, "eglGetProcAddress"));
  bool ok =
      lib.get_proc != nullptr && load(lib, lib.get_platform_display, "eglGetPlatformDisplay") &&
      load(lib, lib.initialize, "eglInitialize") && load(lib, lib.terminate, "eglTerminate") &&
      load(lib, lib.query_string, "eglQueryString") && load(lib, lib.bind_api, "eglBindAPI") &&
      load(lib, lib.choose_config, "eglChooseConfig") &&
      load(lib, lib.create_context, "eglCreateContext") &&
      load(lib, lib.destroy_context, "eglDestroyContext") &&
      load(lib, lib.make_current, "eglMakeCurrent") && load(lib, lib.get_error, "eglGetError");
  if (!ok) {
    return make_error(ErrorKind::kRender, "EGL backend: libEGL.so.1 lacks EGL 1.5 entry points");
  }
  load(lib, lib.query_devices, "eglQueryDevicesEXT");
  load(lib, lib.query_device_string, "eglQueryDeviceStringEXT");

  std::string name = "egl-device";
  EGLDisplay display = options.allow_device ? open_device_display(lib) : EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (display != EGL_NO_DISPLAY && lib.initialize(display, &major, &minor) != EGL_TRUE) {
    display = EGL_NO_DISPLAY;
  }
  if (display == EGL_NO_DISPLAY) {
    name = "egl-surfaceless";
    display = lib.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY || lib.initialize(display, &major, &minor) != EGL_TRUE) {
      return make_error(ErrorKind::kRender,
                        "EGL backend: cannot open Mesa's surfaceless platform (" +
                            egl_error_name(lib.get_error()) +
                            "); install libegl-mesa0 and libgl1-mesa-dri, or use ContextOptions.backend osmesa");
    }
  }
  if (lib.bind_api(EGL_OPENGL_ES_API) != EGL_TRUE) {
    lib.terminate(display);
    return make_error(ErrorKind::kRender, "EGL backend: the driver has no OpenGL ES API");
  }
  const char* exts = lib.query_string(display, EGL_EXTENSIONS);
  EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR
  if (!has_ext(exts, "EGL_KHR_no_config_context") &&
      !has_ext(exts, "EGL_MESA_configless_context")) {
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_NONE};
    EGLint n = 0;
    if (lib.choose_config(display, attribs, &config, 1, &n) != EGL_TRUE || n == 0) {
      lib.terminate(display);
      return make_error(ErrorKind::kRender, "EGL backend: no OpenGL ES 3 config");
    }
  }
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                                EGL_NONE};
  EGLContext context = lib.create_context(display, config, EGL_NO_CONTEXT, ctx_attribs);
  if (context == EGL_NO_CONTEXT) {
    std::string err = egl_error_name(lib.get_error());
    lib.terminate(display);
    return make_error(ErrorKind::kRender, "EGL backend: cannot create an OpenGL ES 3.0 context (" +
                                              err + "); is libgl1-mesa-dri installed?");
  }
  auto ctx = std::make_unique<EglContext>(lib, display, context, name);
  if (Status s = ctx->make_current(); !s) return std::move(s).error();
  return std::unique_ptr<GlContext>(std::move(ctx));
}

}  // namespace toyrun
