// YamlTree: a YAML document read through yaml-cpp's event API into a plain tree with positions.
//
// Private to the script loader. Unlike YAML::Load it keeps duplicate keys (so the loader can
// report them), never expands aliases (anchors and aliases are errors), rejects tags and extra
// documents, and bounds nesting twice: a pre-scan of the text rejects deep [ { nesting before
// yaml-cpp sees it, and the event handler stops at kMaxScriptNesting open lists and maps, so
// yaml-cpp's recursive parser never goes deeper than that.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gamecam::game::detail {

/// 1-based line and column in the script text.
struct Pos {
  int line = 1;
  int column = 1;
};

/// One YAML node.
struct YamlNode {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  Pos pos;                    ///< where the node starts
  bool quoted = false;        ///< Scalar: written in quotes
  bool implicitNull = false;  ///< Null: nothing was written (`key:`), pos is the next token's
  std::string value;          ///< Scalar: the text
  /// Sequence: the items. Map: key 0, value 0, key 1, value 1, ... (duplicates kept).
  std::vector<YamlNode> children;
};

/// Parses `text` (one YAML document) into a tree. An empty stream gives a Null root with
/// implicitNull set. Throws ScriptError naming `file` on invalid YAML, anchors, aliases, tags,
/// more than one document or nesting deeper than kMaxScriptNesting.
YamlNode ParseYamlTree(std::string_view text, const std::string& file);

/// Rejects text whose [ and { nesting (outside quotes and comments) exceeds kMaxScriptNesting,
/// by throwing ScriptError at the first bracket too deep. Cheap, no recursion.
void CheckFlowNesting(std::string_view text, const std::string& file);

}  // namespace gamecam::game::detail
