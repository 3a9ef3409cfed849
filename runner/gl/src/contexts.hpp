// Private: the backend factories behind create_context().
#pragma once

#include "toyrun/gl_context.hpp"

namespace toyrun {

Result<std::unique_ptr<GlContext>> create_egl_context(const ContextOptions& options);
Result<std::unique_ptr<GlContext>> create_osmesa_context(const ContextOptions& options);

}  // namespace toyrun
