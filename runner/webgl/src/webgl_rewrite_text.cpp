// The WebGL2 rewrite's edit buffer and the zero values of types.
#include "webgl_rewrite.hpp"

namespace toyrun::webgl_rewrite {

std::string apply_edits(const std::string& text, const std::vector<Edit>& edits) {
  std::string out;
  out.reserve(text.size() + 64 * edits.size());
  size_t pos = 0;
  for (const Edit& e : edits) {
    out.append(text, pos, e.offset - pos);
    out += e.text;
    pos = e.offset + e.length;
  }
  out.append(text, pos, std::string::npos);
  return out;
}

size_t unapply_offset(const std::vector<Edit>& edits, size_t offset) {
  long delta = 0;
  for (const Edit& e : edits) {
    const size_t start = e.offset + delta;
    if (offset >= start + e.text.size()) {
      delta += static_cast<long>(e.text.size()) - static_cast<long>(e.length);
    } else if (offset >= start) {
      return e.offset;
    } else {
      break;
    }
  }
  return offset - delta;
}
namespace {

std::string scalar_zero(glslang::TBasicType t) {
  switch (t) {
    case glslang::EbtFloat:
      return "0.0";
    case glslang::EbtInt:
      return "0";
    case glslang::EbtUint:
      return "0u";
    case glslang::EbtBool:
      return "false";
    default:
      return "";
  }
}

std::optional<std::string> type_name(const glslang::TType& t) {
  if (t.isArray()) return std::nullopt;
  if (t.getBasicType() == glslang::EbtStruct) {
    std::string n = t.getTypeName().c_str();
    if (n.empty() || n.find('@') != std::string::npos) return std::nullopt;  // anonymous
    return n;
  }
  std::string prefix;
  switch (t.getBasicType()) {
    case glslang::EbtFloat:
      break;
    case glslang::EbtInt:
      prefix = 'i';
      break;
    case glslang::EbtUint:
      prefix = 'u';
      break;
    case glslang::EbtBool:
      prefix = 'b';
      break;
    default:
      return std::nullopt;
  }
  if (t.isMatrix()) {
    if (t.getBasicType() != glslang::EbtFloat) return std::nullopt;
    const int c = t.getMatrixCols(), r = t.getMatrixRows();
    return c == r ? "mat" + std::to_string(c) : "mat" + std::to_string(c) + "x" + std::to_string(r);
  }
  if (t.isVector()) return prefix + "vec" + std::to_string(t.getVectorSize());
  switch (t.getBasicType()) {
    case glslang::EbtFloat:
      return "float";
    case glslang::EbtInt:
      return "int";
    case glslang::EbtUint:
      return "uint";
    default:
      return "bool";
  }
}

}  // namespace

std::optional<std::string> zero_of(const glslang::TType& t, int depth) {
  if (depth > 16) return std::nullopt;
  if (t.isArray()) {
    if (t.isUnsizedArray() || t.getArraySizes()->getNumDims() != 1) return std::nullopt;
    const int n = t.getOuterArraySize();
    if (n < 1 || n > kMaxArrayElements) return std::nullopt;
    glslang::TType element(t, 0);
    auto name = type_name(element);
    auto zero = zero_of(element, depth + 1);
    if (!name || !zero) return std::nullopt;
    std::string s = *name + "[" + std::to_string(n) + "](";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + *zero;
    return s + ")";
  }
  if (t.getBasicType() == glslang::EbtStruct) {
    auto name = type_name(t);
    if (!name) return std::nullopt;
    std::string s = *name + "(";
    bool first = true;
    for (const glslang::TTypeLoc& member : *t.getStruct()) {
      auto z = zero_of(*member.type, depth + 1);
      if (!z) return std::nullopt;
      s += (first ? "" : ", ") + *z;
      first = false;
    }
    return s + ")";
  }
  std::string scalar = scalar_zero(t.getBasicType());
  auto name = type_name(t);
  if (scalar.empty() || !name) return std::nullopt;
  if (t.isMatrix() || t.isVector()) return *name + "(" + scalar + ")";
  return scalar;
}

std::optional<std::string> zero_of_keyword(std::string_view w) {
  if (w == "float") return "0.0";
  if (w == "int") return "0";
  if (w == "uint") return "0u";
  if (w == "bool") return "false";
  if (w.size() == 4 && w.substr(0, 3) == "vec") return std::string(w) + "(0.0)";
  if (w.size() == 5 && w.substr(1, 3) == "vec") {
    if (w[0] == 'i') return std::string(w) + "(0)";
    if (w[0] == 'u') return std::string(w) + "(0u)";
    if (w[0] == 'b') return std::string(w) + "(false)";
  }
  if (w.substr(0, 3) == "mat" && glsl::is_builtin_type(w)) return std::string(w) + "(0.0)";
  return std::nullopt;
}
}  // namespace toyrun::webgl_rewrite
