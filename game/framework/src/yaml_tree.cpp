// YamlTree: yaml-cpp events -> YamlNode tree, with anchors, aliases, tags and depth bounded.
#include "yaml_tree.h"

#include <sstream>
#include <utility>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <gamecam/game/script.h>
#include <gamecam/game/script_error.h>

namespace gamecam::game::detail {
namespace {

Pos PosOf(const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0 || mark.column < 0) return Pos{};
  return Pos{mark.line + 1, mark.column + 1};
}

const std::string kNoAnchors = "plain values (anchors, aliases and merge keys are not supported)";

class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      Fail(mark, "a second YAML document", "one document per script (remove the '---' line)");
    }
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    CheckAnchor(mark, anchor);
    YamlNode n;
    n.kind = YamlNode::Kind::Null;
    n.pos = PosOf(mark);
    n.implicitNull = !ExplicitNullAt(mark);
    Add(std::move(n));
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    Fail(mark, "an alias (*name)", kNoAnchors);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    CheckAnchor(mark, anchor);
    CheckTag(mark, tag);
    YamlNode n;
    n.kind = YamlNode::Kind::Scalar;
    n.pos = PosOf(mark);
    n.quoted = tag == "!";
    n.value = value;
    Add(std::move(n));
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(YamlNode::Kind::Sequence, mark, tag, anchor);
  }
  void OnSequenceEnd() override { Close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(YamlNode::Kind::Map, mark, tag, anchor);
  }
  void OnMapEnd() override { Close(); }

  void OnAnchor(const YAML::Mark& mark, const std::string& name) override {
    Fail(mark, "an anchor (&" + name.substr(0, 40) + ")", kNoAnchors);
  }

  bool hasRoot() const { return hasRoot_; }
  YamlNode takeRoot() { return std::move(root_); }

 private:
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& problem,
                         const std::string& expected) const {
    const Pos p = PosOf(mark);
    throw ScriptError(file_, p.line, p.column, problem, expected);
  }

  void CheckAnchor(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor) Fail(mark, "an anchor (&name)", kNoAnchors);
  }

  void CheckTag(const YAML::Mark& mark, const std::string& tag) const {
    // "?": untagged plain; "!": quoted (or the non-specific tag). Anything else was written.
    if (tag != "?" && tag != "!" && !tag.empty()) {
      Fail(mark, "a tag (" + tag.substr(0, 60) + ")", "an untagged value (tags are not supported)");
    }
  }

  bool ExplicitNullAt(const YAML::Mark& mark) const {
    if (mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text_.size()) return false;
    const std::string_view rest = text_.substr(static_cast<std::size_t>(mark.pos));
    for (std::string_view word : {"~", "null", "Null", "NULL"}) {
      if (rest.substr(0, word.size()) == word) return true;
    }
    return false;
  }

  void Open(YamlNode::Kind kind, const YAML::Mark& mark, const std::string& tag,
            YAML::anchor_t anchor) {
    CheckAnchor(mark, anchor);
    CheckTag(mark, tag);
    if (static_cast<int>(stack_.size()) >= kMaxScriptNesting) {
      Fail(mark, "lists and maps nested more than " + std::to_string(kMaxScriptNesting) + " deep",
           "at most " + std::to_string(kMaxScriptNesting) + " levels of nesting");
    }
    YamlNode n;
    n.kind = kind;
    n.pos = PosOf(mark);
    stack_.push_back(std::move(n));
  }

  void Close() {
    if (stack_.empty()) return;  // unbalanced events cannot happen; be safe anyway
    YamlNode n = std::move(stack_.back());
    stack_.pop_back();
    Add(std::move(n));
  }

  // The top-level timeline's events are counted as they arrive: a script with too many is
  // refused before they are stored.
  bool AddsTimelineEvent() const {
    if (stack_.size() != 2 || stack_[0].kind != YamlNode::Kind::Map ||
        stack_[1].kind != YamlNode::Kind::Sequence) {
      return false;
    }
    const std::vector<YamlNode>& top = stack_[0].children;
    return top.size() % 2 == 1 && top.back().kind == YamlNode::Kind::Scalar &&
           top.back().value == "timeline";
  }

  void Add(YamlNode n) {
    if (AddsTimelineEvent() && stack_[1].children.size() >= kMaxScriptEvents) {
      throw ScriptError(
          file_, n.pos.line, n.pos.column,
          "the timeline has more than " + std::to_string(kMaxScriptEvents) + " events",
          "at most " + std::to_string(kMaxScriptEvents) +
              " events; split the playthrough into several scripts");
    }
    if (stack_.empty()) {
      root_ = std::move(n);
      hasRoot_ = true;
    } else {
      stack_.back().children.push_back(std::move(n));
    }
  }

  std::string_view text_;
  const std::string& file_;
  int documents_ = 0;
  std::vector<YamlNode> stack_;
  YamlNode root_;
  bool hasRoot_ = false;
};

}  // namespace

void CheckFlowNesting(std::string_view text, const std::string& file) {
  enum class State { Normal, DoubleQuoted, SingleQuoted, Comment };
  State state = State::Normal;
  int depth = 0;
  int line = 1;
  int column = 1;
  char prev = '\n';
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool tokenStart = prev == '\n' || prev == '\r' || prev == ' ' || prev == '\t' ||
                            prev == '[' || prev == '{' || prev == ',' || prev == ':';
    switch (state) {
      case State::Normal:
        if (c == '#' && (prev == '\n' || prev == '\r' || prev == ' ' || prev == '\t')) {
          state = State::Comment;
        } else if (c == '"' && tokenStart) {
          state = State::DoubleQuoted;
        } else if (c == '\'' && tokenStart) {
          state = State::SingleQuoted;
        } else if (c == '[' || c == '{') {
          if (++depth > kMaxScriptNesting) {
            throw ScriptError(
                file, line, column,
                "lists and maps nested more than " + std::to_string(kMaxScriptNesting) + " deep",
                "at most " + std::to_string(kMaxScriptNesting) + " levels of nesting");
          }
        } else if ((c == ']' || c == '}') && depth > 0) {
          --depth;
        }
        break;
      case State::DoubleQuoted:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
          ++i;  // an escaped character (never a newline, so the line count stays right)
          ++column;
        } else if (c == '"') {
          state = State::Normal;
        }
        break;
      case State::SingleQuoted:
        if (c == '\'') {
          if (i + 1 < text.size() && text[i + 1] == '\'') {
            ++i;  // '' is an escaped quote
            ++column;
          } else {
            state = State::Normal;
          }
        }
        break;
      case State::Comment:
        if (c == '\n') state = State::Normal;
        break;
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    prev = c;
  }
}

YamlNode ParseYamlTree(std::string_view text, const std::string& file) {
  CheckFlowNesting(text, file);
  std::istringstream in{std::string(text)};
  TreeBuilder builder(text, file);
  try {
    YAML::Parser parser(in);
    if (parser.HandleNextDocument(builder)) {
      // A second document is an error (reported from OnDocumentStart).
      parser.HandleNextDocument(builder);
    }
  } catch (const YAML::Exception& e) {
    const Pos p = PosOf(e.mark);
    throw ScriptError(file, p.line, p.column, "invalid YAML: " + e.msg, "valid YAML syntax");
  }
  if (!builder.hasRoot()) {
    YamlNode empty;
    empty.implicitNull = true;
    return empty;
  }
  return builder.takeRoot();
}

}  // namespace gamecam::game::detail
