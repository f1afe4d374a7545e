// Strict loading of one YAML document, shared by the scene reader (io) and the servo task
// reader (servo); header-only because yaml-cpp stays a private dependency of each.
// A file must hold exactly one document, every mapping key must be a plain name given
// once, and every yaml-cpp exception becomes an InputError naming the file and line.
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "viscon/common/error.h"

namespace viscon::yaml {

/// "SOURCE:LINE:COL" of `mark` (1-based), or SOURCE when yaml-cpp gives no position.
inline std::string where(const std::string& source, const YAML::Mark& mark) {
  if (mark.line < 0) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

namespace detail {

// Walks the tree: complex and duplicate keys are errors. Aliases are walked again where
// they are used, so the walk is bounded (an alias bomb is refused, not expanded).
class KeyCheck {
 public:
  explicit KeyCheck(const std::string& source) : source_(source) {}

  void walk(const YAML::Node& node, const std::string& path, int depth) {
    if (++visited_ > kMaxNodes)
      throw InputError(where(source_, node.Mark()) + ": more than 1000000 YAML nodes (are " +
                       "aliases expanding?); expected a smaller file");
    if (depth > kMaxDepth)
      throw InputError(where(source_, node.Mark()) + ": " + path +
                       ": nested more than 64 levels deep");
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i)
        walk(node[i], path + "[" + std::to_string(i) + "]", depth + 1);
    } else if (node.IsMap()) {
      walkMap(node, path, depth);
    }
  }

 private:
  static constexpr long kMaxNodes = 1000000;
  static constexpr int kMaxDepth = 64;

  void walkMap(const YAML::Node& node, const std::string& path, int depth) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())
        throw InputError(where(source_, kv.first.Mark()) + ": " +
                         (path.empty() ? "(top level)" : path) +
                         ": a key that is not a plain name; expected 'name: value'");
      const std::string name = kv.first.Scalar();
      const std::string key = path.empty() ? name : path + "." + name;
      const auto [it, fresh] = seen.emplace(name, kv.first.Mark());
      if (!fresh)
        throw InputError(where(source_, kv.first.Mark()) + ": " + key +
                         ": duplicate key (first given at line " +
                         std::to_string(it->second.line + 1) + "); expected each key once");
      walk(kv.second, key, depth + 1);
    }
  }

  const std::string& source_;
  long visited_ = 0;
};

}  // namespace detail

namespace detail {

// Notes where the first content (a scalar, alias, sequence or map) of the documents it is
// handed begins; empty documents leave it unset.
class ContentMark : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { note(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    note(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    note(m);
  }
  void OnMapEnd() override {}
  std::optional<YAML::Mark> content;

 private:
  void note(const YAML::Mark& m) {
    if (!content) content = m;
  }
};

// Throws when the text holds a document with content after the first. Walks the events
// only (no nodes), and at most kMaxDocuments documents: yaml-cpp 0.7 reports documents
// without end after a top-level flow collection followed by a comma ("[1],"), which
// YAML::LoadAll collects until memory runs out.
inline void refuseSecondDocument(const std::string& text, const std::string& source) {
  constexpr int kMaxDocuments = 1000;
  std::istringstream in(text);
  YAML::Parser parser(in);
  ContentMark first;
  if (!parser.HandleNextDocument(first)) return;
  for (int k = 1;; ++k) {
    ContentMark later;
    if (!parser.HandleNextDocument(later)) return;
    if (later.content)
      throw InputError(where(source, *later.content) +
                       ": a second YAML document (after '---'); expected one document per file");
    if (k >= kMaxDocuments)
      throw InputError(source + ": YAML syntax error: text after the document's top-level "
                       "value (a flow collection followed by ','?); expected one document");
  }
}

}  // namespace detail

/// Parses `text` as exactly one YAML document (a null node when the text holds none) and
/// checks its keys. Throws InputError "SOURCE:LINE:COL: problem" for a syntax error, a
/// second document, a key that is not a plain name, or a key given twice in one mapping.
inline YAML::Node loadDocument(const std::string& text, const std::string& source) {
  YAML::Node doc;
  try {
    detail::refuseSecondDocument(text, source);
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where(source, e.mark) + ": YAML syntax error: " + e.msg);
  }
  if (!doc) return YAML::Node();
  detail::KeyCheck(source).walk(doc, "", 0);
  return doc;
}

}  // namespace viscon::yaml
