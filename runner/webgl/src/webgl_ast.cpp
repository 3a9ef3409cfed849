// What glslang's AST says, for the WebGL2 rewrite: types, function signatures, dynamic index
// nodes and every use of every variable.
#include "webgl_rewrite.hpp"

namespace toyrun::webgl_rewrite {
namespace {

class AstCollector : public glslang::TIntermTraverser {
 public:
  AstCollector(const LocMap& locs, Ast& ast) : locs_(locs), ast_(ast) {}

  void collect(TIntermNode* root) {
    glslang::TIntermAggregate* seq = root ? root->getAsAggregate() : nullptr;
    if (seq == nullptr) return;
    for (TIntermNode* child : seq->getSequence()) {
      glslang::TIntermAggregate* agg = child->getAsAggregate();
      if (agg != nullptr && agg->getOp() == glslang::EOpFunction) {
        std::string mangled = agg->getName().c_str();
        std::string name = mangled.substr(0, mangled.find('('));
        if (name == "main") continue;  // the prelude's
        function(agg, name);
        continue;
      }
      function_ = -1;
      child->traverse(this);
    }
  }

  void visitSymbol(glslang::TIntermSymbol* s) override {
    Occurrence o;
    o.name = s->getName().c_str();
    o.id = s->getId();
    o.type = &s->getType();
    o.storage = s->getQualifier().storage;
    o.offset = locs_.offset(s->getLoc());
    o.function = function_;
    o.assigned = s == assigned_;
    note_structs(s->getType());
    if (function_ < 0 && o.storage == glslang::EvqGlobal) ast_.globals.emplace(o.name, o.type);
    ast_.occurrences.push_back(std::move(o));
  }

  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* b) override {
    if (b->getOp() == glslang::EOpAssign) assigned_ = b->getLeft()->getAsSymbolNode();
    if (b->getOp() != glslang::EOpIndexIndirect) return true;
    const glslang::TType& base = b->getLeft()->getType();
    IndexFact f;
    f.offset = locs_.offset(b->getLoc());
    if (base.isArray()) {
      if (!base.isUnsizedArray()) f.size = base.getOuterArraySize();
    } else if (base.isMatrix()) {
      f.size = base.getMatrixCols();
    } else if (base.isVector()) {
      f.size = base.getVectorSize();
    }
    if (base.isOpaque() || base.containsOpaque() || base.getBasicType() == glslang::EbtBlock) {
      f.size = 0;
    }
    f.uint_index = b->getRight()->getType().getBasicType() == glslang::EbtUint;
    if (f.size > 0) ast_.indices.push_back(f);
    return true;
  }

 private:
  void function(glslang::TIntermAggregate* agg, const std::string& name) {
    FunctionFact f;
    f.name = name;
    f.result = &agg->getType();
    f.paren_offset = locs_.offset(agg->getLoc());
    note_structs(agg->getType());
    glslang::TIntermSequence& seq = agg->getSequence();
    if (!seq.empty() && seq[0]->getAsAggregate() != nullptr) {
      for (TIntermNode* p : seq[0]->getAsAggregate()->getSequence()) {
        glslang::TIntermSymbol* s = p->getAsSymbolNode();
        if (s == nullptr) continue;
        note_structs(s->getType());
        if (s->getQualifier().storage != glslang::EvqOut) continue;
        f.out_params.push_back({s->getName().c_str(), &s->getType()});
      }
    }
    if (seq.size() > 1 && seq.back()->getAsAggregate() != nullptr) {
      glslang::TIntermSequence& body = seq.back()->getAsAggregate()->getSequence();
      if (!body.empty() && body.back()->getAsBranchNode() != nullptr &&
          body.back()->getAsBranchNode()->getFlowOp() == glslang::EOpReturn) {
        f.ends_with_return = true;
      }
    }
    ast_.functions.push_back(std::move(f));
    function_ = static_cast<int>(ast_.functions.size() - 1);
    for (size_t i = 1; i < seq.size(); ++i) seq[i]->traverse(this);
    function_ = -1;
  }

  void note_structs(const glslang::TType& t, int depth = 0) {
    if (depth > 16 || t.getBasicType() != glslang::EbtStruct) return;
    std::string n = t.getTypeName().c_str();
    if (!ast_.structs.emplace(n, &t).second) return;
    for (const glslang::TTypeLoc& m : *t.getStruct()) note_structs(*m.type, depth + 1);
  }

  const LocMap& locs_;
  Ast& ast_;
  int function_ = -1;
  glslang::TIntermSymbol* assigned_ = nullptr;
};
}  // namespace

Ast collect_ast(TIntermNode* root, const LocMap& locs) {
  Ast ast;
  AstCollector collector(locs, ast);
  collector.collect(root);
  return ast;
}

}  // namespace toyrun::webgl_rewrite
