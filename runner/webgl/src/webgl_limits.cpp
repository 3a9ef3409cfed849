// WebGL's limits (toyrun/webgl_limits.hpp): token lengths, and the macro expansion with ANGLE's
// preprocessor limits (compiler/preprocessor/MacroExpander.cpp), done iteratively: a nested
// expansion of a macro's argument is a frame on an explicit stack, never a recursive call.
#include "toyrun/webgl_limits.hpp"

#include <algorithm>
#include <cctype>
#include <memory>
#include <unordered_map>

#include "webgl_limits_internal.hpp"

namespace toyrun {
namespace webgl_limits {
namespace {

using glsl::MacroDef;
using glsl::Token;
using glsl::TokenKind;

std::string quoted(std::string_view token) {
  if (token.size() > 40) return cat({"'", token.substr(0, 32), "...'"});
  return cat({"'", token, "'"});
}

std::optional<Violation> long_token(std::string_view text, const glsl::Scan& scan,
                                    const WebglLimits& limits) {
  auto check = [&](const Token& t) -> std::optional<Violation> {
    if (t.length <= limits.max_token_length) return std::nullopt;
    return Violation{&t, cat({quoted(text.substr(t.offset, t.length)), " : token too long (",
                              std::to_string(t.length), " characters; WebGL2 allows ",
                              std::to_string(limits.max_token_length), ")"})};
  };
  for (const Token& t : scan.tokens) {  // inactive #if branches too: ANGLE lexes them
    if (auto v = check(t)) return v;
  }
  for (const MacroDef& m : scan.macros) {
    for (const Token& t : m.body) {
      if (auto v = check(t)) return v;
    }
  }
  return std::nullopt;
}

std::string chain_too_deep(const WebglLimits& limits) {
  return cat(
      {"')' : macro invocation chain too deep (WebGL: ANGLE's preprocessor expands a "
       "macro's arguments first, and refuses more than ",
       std::to_string(limits.max_macro_nesting), " macro calls nested in arguments)"});
}

bool has_params(const MacroDef& m) { return m.function_like && !m.params.empty(); }

// A function-like macro called inside the arguments of 1000 others, as the text has it (the
// expansion below finds calls that macros make): refused before any expansion, which for such
// a text costs time in proportion to the depth times the length.
std::optional<Violation> deep_call_chain(std::string_view text, const glsl::Scan& scan,
                                         const std::vector<const Token*>& active,
                                         const WebglLimits& limits) {
  std::vector<int> open;  // for each macro call whose arguments we are in: the paren depth
  int parens = 0;
  const size_t too_deep = static_cast<size_t>(limits.max_macro_nesting) + 1;
  for (size_t i = 0; i < active.size(); ++i) {
    const Token& t = *active[i];
    std::string_view s = text.substr(t.offset, t.length);
    if (t.macro >= 0 && has_params(scan.macros[t.macro]) && i + 1 < active.size() &&
        text.substr(active[i + 1]->offset, 1) == "(") {
      open.push_back(parens);
    } else if (s == "(") {
      ++parens;
    } else if (s == ")") {
      --parens;
      if (!open.empty() && open.back() == parens) {
        if (open.size() == too_deep) {
          return Violation{&t, chain_too_deep(limits)};
        }
        open.pop_back();
      }
    }
  }
  return std::nullopt;
}

class Expander {
 public:
  Expander(std::string_view text, const glsl::Scan& scan, const WebglLimits& limits)
      : text_(text), scan_(scan), limits_(limits), disabled_(scan.macros.size(), 0) {
    for (size_t i = 0; i < scan.macros.size(); ++i) {
      events_.push_back({scan.macros[i].offset, scan.macros[i].name, static_cast<int>(i)});
    }
    for (const glsl::Directive& d : scan.directives) {
      if (d.active && d.name == "undef") events_.push_back({d.offset, undef_name(d.offset), -1});
    }
    std::stable_sort(events_.begin(), events_.end(),
                     [](const Event& a, const Event& b) { return a.offset < b.offset; });
  }

  // Expands `e.active` into `e.tokens`. A malformed macro call (left to the compilers' messages)
  // ends the expansion early, keeping what was made.
  std::optional<Violation> run(Expanded& e);

 private:
  struct Event {
    size_t offset;
    std::string_view name;
    int macro;  // -1: #undef
  };
  struct Context {
    std::vector<XTok> toks;
    size_t pos = 0;
    int macro = -1;
  };
  struct Arg {
    const XTok* b = nullptr;  // the argument as written: a piece of the frame's input when it
    const XTok* e = nullptr;  // came from there only, else `owned`
    bool owned_mode = false;
    std::vector<XTok> owned, expanded;
  };
  struct Call {  // a function-like macro call whose arguments are being expanded
    int macro = -1;
    XTok name, close;
    std::vector<Arg> args;
    size_t next = 0;      // the argument a child frame expands
    size_t produced = 0;  // tokens the expanded arguments have so far
    bool over = false;    // past the limit: the next token is the one ANGLE names
    std::vector<int> reenable;
  };
  struct Frame {
    const XTok* in = nullptr;
    const XTok* end = nullptr;
    std::vector<Context> contexts;
    size_t context_tokens = 0;
    int depth_left = 0;
    std::vector<XTok> out;  // a child frame's expanded argument
    std::unique_ptr<Call> call;
  };

  std::string_view undef_name(size_t offset) const {
    size_t i = text_.find("undef", offset) + 5;
    while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t')) ++i;
    size_t n = 0;
    while (i + n < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[i + n])) || text_[i + n] == '_')) {
      ++n;
    }
    return text_.substr(i, n);
  }
  std::string_view text_of(const XTok& t) const {
    return text_.substr(t.tok->offset, t.tok->length);
  }
  void apply_events(size_t offset) {
    for (; next_event_ < events_.size() && events_[next_event_].offset < offset; ++next_event_) {
      const Event& ev = events_[next_event_];
      if (ev.macro >= 0) {
        defined_[ev.name] = ev.macro;
      } else {
        defined_.erase(ev.name);
      }
    }
  }
  int lookup(std::string_view name) const {
    auto it = defined_.find(name);
    return it == defined_.end() ? -1 : it->second;
  }
  void fail(const XTok& at, std::string message) {
    if (!violation_) violation_ = Violation{(*active_)[at.origin], std::move(message)};
  }
  bool charge(size_t n) {
    work_ += n;
    if (work_ <= limits_.max_expanded_tokens) return true;
    const Frame& top = frames_.front();
    const XTok& at = top.in > begin_ ? top.in[-1] : *begin_;
    fail(at,
         cat({"macro expansion too large: more than ", std::to_string(limits_.max_expanded_tokens),
              " tokens (toyrun's limit, not WebGL's: toyrun stops expanding this shader's "
              "macros there, before glslang and the driver)"}));
    return false;
  }
  std::string out_of_memory(std::string_view token) const {
    return cat({"'", token,
                // NOLINTNEXTLINE(bugprone-suspicious-missing-comma): one message in two literals
                "' : out of memory (WebGL: ANGLE's preprocessor refuses a macro call whose "
                "arguments or replacement expand to more than ",
                std::to_string(limits_.max_macro_call_tokens), " tokens)"});
  }

  void pop_context(Frame& f, std::vector<int>* defer);
  bool next(Frame& f, XTok& t, std::vector<int>* defer, const XTok** from_input);
  bool next_is_lparen(Frame& f);
  void handle(Frame& f, XTok t);
  void emit(const XTok& t);
  void push_context(Frame& f, int macro, std::vector<XTok> replacement);
  void collect(Frame& f, int macro, const XTok& name);
  void step_call();
  void finish_child();
  std::vector<XTok> substitute(const Frame& f, const Call& call);

  std::string_view text_;
  const glsl::Scan& scan_;
  const WebglLimits& limits_;
  std::vector<Event> events_;
  size_t next_event_ = 0;
  std::unordered_map<std::string_view, int> defined_;
  std::vector<char> disabled_;  // per macro: being expanded (ANGLE's Macro::disabled)
  std::vector<Frame> frames_;   // [0]: the text itself; then one per argument being expanded
  const std::vector<const Token*>* active_ = nullptr;
  const XTok* begin_ = nullptr;
  std::vector<XTok>* out_ = nullptr;
  size_t work_ = 0;
  bool gave_up_ = false;
  std::optional<Violation> violation_;
};

std::optional<Violation> Expander::run(Expanded& e) {
  std::vector<XTok> input;
  input.reserve(e.active.size());
  for (size_t i = 0; i < e.active.size(); ++i) {
    input.push_back({e.active[i], static_cast<uint32_t>(i), false});
  }
  active_ = &e.active;
  begin_ = input.data();
  out_ = &e.tokens;
  Frame top;
  top.in = input.data();
  top.end = input.data() + input.size();
  top.depth_left = limits_.max_macro_nesting;
  frames_.push_back(std::move(top));
  while (!violation_ && !gave_up_) {
    Frame& f = frames_.back();
    if (f.call) {
      step_call();
      continue;
    }
    XTok t;
    if (!next(f, t, nullptr, nullptr)) {
      if (frames_.size() == 1 || violation_) break;
      finish_child();
      continue;
    }
    handle(f, t);
  }
  return violation_;
}

void Expander::pop_context(Frame& f, std::vector<int>* defer) {
  Context& c = f.contexts.back();
  if (defer) {
    defer->push_back(c.macro);  // re-enabled once the call's arguments are expanded
  } else {
    disabled_[c.macro] = 0;
  }
  f.context_tokens -= c.toks.size();
  f.contexts.pop_back();
}

bool Expander::next(Frame& f, XTok& t, std::vector<int>* defer, const XTok** from_input) {
  while (!f.contexts.empty() && f.contexts.back().pos == f.contexts.back().toks.size()) {
    pop_context(f, defer);
  }
  if (from_input) *from_input = nullptr;
  if (!f.contexts.empty()) {
    Context& c = f.contexts.back();
    t = c.toks[c.pos++];
    return charge(1);
  }
  if (f.in == f.end) return false;
  if (from_input) *from_input = f.in;
  t = *f.in++;
  if (&f == &frames_.front()) apply_events(t.tok->offset);
  return charge(1);
}

bool Expander::next_is_lparen(Frame& f) {
  while (!f.contexts.empty() && f.contexts.back().pos == f.contexts.back().toks.size()) {
    pop_context(f, nullptr);
  }
  const XTok* t = nullptr;
  if (!f.contexts.empty()) {
    t = &f.contexts.back().toks[f.contexts.back().pos];
  } else if (f.in != f.end) {
    t = f.in;
  }
  return t != nullptr && text_of(*t) == "(";
}

void Expander::handle(Frame& f, XTok t) {
  if (t.tok->kind != TokenKind::kIdentifier || t.no_expand) return emit(t);
  const int m = lookup(text_of(t));
  if (m < 0) return emit(t);
  if (disabled_[m]) {
    t.no_expand = true;
    return emit(t);
  }
  const MacroDef& def = scan_.macros[m];
  if (def.function_like) {
    if (!next_is_lparen(f)) return emit(t);
    return collect(f, m, t);
  }
  if (!charge(def.body.size())) return;
  std::vector<XTok> replacement;
  replacement.reserve(def.body.size());
  for (const Token& b : def.body) replacement.push_back({&b, t.origin, false});
  push_context(f, m, std::move(replacement));
}

void Expander::emit(const XTok& t) {
  if (frames_.size() == 1) {
    out_->push_back(t);
    return;
  }
  Call& call = *frames_[frames_.size() - 2].call;
  if (call.over) return fail(call.name, out_of_memory(text_of(t)));
  frames_.back().out.push_back(t);
  // ANGLE counts the tokens of all the call's expanded arguments with those of the calls still
  // open around it, and names the token after the one that passed the limit.
  call.over =
      ++call.produced + frames_[frames_.size() - 2].context_tokens > limits_.max_macro_call_tokens;
}

void Expander::push_context(Frame& f, int macro, std::vector<XTok> replacement) {
  disabled_[macro] = 1;
  f.context_tokens += replacement.size();
  f.contexts.push_back({std::move(replacement), 0, macro});
}

void Expander::collect(Frame& f, int macro, const XTok& name) {
  auto call = std::make_unique<Call>();
  call->macro = macro;
  call->name = name;
  XTok t;
  const XTok* src = nullptr;
  if (!next(f, t, &call->reenable, &src)) return;  // the '('
  call->args.emplace_back();
  for (int open = 1;;) {
    if (!next(f, t, &call->reenable, &src)) {
      gave_up_ = true;  // unterminated: the compilers say so
      return;
    }
    std::string_view s = text_of(t);
    open += s == "(" ? 1 : s == ")" ? -1 : 0;
    if (open == 0) {
      call->close = t;
      break;
    }
    if (s == "," && open == 1) {
      call->args.emplace_back();
      continue;
    }
    Arg& a = call->args.back();
    if (!a.owned_mode && src != nullptr && (a.b == nullptr || a.e == src)) {
      if (a.b == nullptr) a.b = src;
      a.e = src + 1;
      continue;
    }
    if (!a.owned_mode) a.owned.assign(a.b, a.e);
    a.owned_mode = true;
    a.owned.push_back(t);
  }
  for (Arg& a : call->args) {
    if (a.owned_mode) {
      a.b = a.owned.data();
      a.e = a.b + a.owned.size();
    }
  }
  const MacroDef& def = scan_.macros[macro];
  if (def.params.empty() && call->args.size() == 1 && call->args[0].b == call->args[0].e) {
    call->args.clear();
  }
  if (call->args.size() != def.params.size()) {
    gave_up_ = true;  // the wrong number of arguments: the compilers say so
    return;
  }
  f.call = std::move(call);
}

void Expander::step_call() {
  Frame& f = frames_.back();
  Call& call = *f.call;
  if (call.next < call.args.size()) {
    if (f.depth_left < 1) {
      return fail(call.close, chain_too_deep(limits_));
    }
    Frame child;
    child.in = call.args[call.next].b;
    child.end = call.args[call.next].e;
    child.depth_left = f.depth_left - 1;
    frames_.push_back(std::move(child));  // `f` and `call` move with the vector from here
    return;
  }
  for (int m : call.reenable) disabled_[m] = 0;
  std::vector<XTok> replacement = substitute(f, call);
  if (violation_) return;
  const int macro = call.macro;
  f.call.reset();
  push_context(f, macro, std::move(replacement));
}

void Expander::finish_child() {
  Frame child = std::move(frames_.back());
  frames_.pop_back();
  Call& call = *frames_.back().call;
  if (call.over) return fail(call.name, out_of_memory(""));
  call.args[call.next++].expanded = std::move(child.out);
}

std::vector<XTok> Expander::substitute(const Frame& f, const Call& call) {
  const MacroDef& def = scan_.macros[call.macro];
  std::vector<XTok> out;
  for (const Token& b : def.body) {
    if (!out.empty() && out.size() + f.context_tokens > limits_.max_macro_call_tokens) {
      fail(call.name, out_of_memory(text_of(out.back())));
      return {};
    }
    auto p = def.params.end();
    if (b.kind == TokenKind::kIdentifier) {
      p = std::find(def.params.begin(), def.params.end(), text_.substr(b.offset, b.length));
    }
    if (p == def.params.end()) {
      out.push_back({&b, call.name.origin, false});
      continue;
    }
    const std::vector<XTok>& arg = call.args[p - def.params.begin()].expanded;
    if (!charge(arg.size())) return {};
    out.insert(out.end(), arg.begin(), arg.end());
  }
  return out;
}

}  // namespace
}  // namespace webgl_limits

std::vector<RawDiagnostic> check_webgl_limits(std::string_view text, int user_first_line,
                                              const WebglLimits& limits) {
  using namespace webgl_limits;
  const glsl::Scan scan = glsl::scan(text);
  std::vector<Violation> found;
  if (auto v = long_token(text, scan, limits)) found.push_back(std::move(*v));
  if (found.empty() && scan.conditionals_ok) {
    Expanded e;
    for (const Token& t : scan.tokens) {
      if (t.active) e.active.push_back(&t);
    }
    std::optional<Violation> v = deep_call_chain(text, scan, e.active, limits);
    if (!v) v = Expander(text, scan, limits).run(e);
    if (v) {
      found.push_back(std::move(*v));
    } else if (!e.tokens.empty()) {
      found = check_tree(Stream(text, e), limits);
    }
  }
  std::vector<RawDiagnostic> out;
  for (const Violation& v : found) {
    RawDiagnostic d{Severity::kError, -1, 0, 0, v.message};
    if (v.at != nullptr && v.at->line >= user_first_line) {
      d.source_string = 0;
      d.line = v.at->line - user_first_line + 1;
      d.column = v.at->column;
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace toyrun
