#include "core/json_read.hpp"

#include <nlohmann/json.hpp>

namespace helix {

std::size_t first_too_deep(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;  // unbalanced text is the parser's to report
    }
  }
  return std::string_view::npos;
}

nlohmann::json parse_json(std::string_view text, const std::string& source, const std::string& what,
                          ErrorKind kind, std::size_t byte_base, ByteWhere where_at) {
  auto at = [&](std::size_t byte) {
    return where_at ? where_at(source, byte_base + byte)
                    : source + ": byte " + std::to_string(byte_base + byte);
  };
  if (const std::size_t deep = first_too_deep(text); deep != std::string_view::npos)
    throw Error(
        kind, at(deep),
        what + "not valid JSON: nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann counts bytes from 1 (the byte it stopped after).
    throw Error(kind, at(e.byte > 0 ? e.byte - 1 : 0), what + "not valid JSON: " + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number out of double's range
    throw Error(kind, source, what + "not valid JSON: " + e.what());
  }
}

}  // namespace helix
