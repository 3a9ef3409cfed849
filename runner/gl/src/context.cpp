#include "contexts.hpp"

namespace toyrun {

const char* to_string(Backend backend) { return backend == Backend::kEgl ? "egl" : "osmesa"; }

Result<Backend> parse_backend(const std::string& name) {
  if (name == "egl") return Backend::kEgl;
  if (name == "osmesa") return Backend::kOsmesa;
  return make_error(ErrorKind::kUsage, name + ": expected egl or osmesa");
}

Result<std::unique_ptr<GlContext>> create_context(const ContextOptions& options) {
  return options.backend == Backend::kEgl ? create_egl_context(options)
                                          : create_osmesa_context(options);
}

}  // namespace toyrun
