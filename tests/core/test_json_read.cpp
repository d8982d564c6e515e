/// core/json_read: the one JSON reader every JSON input goes through refuses nesting deeper than
/// kMaxJsonDepth before nlohmann's parser sees it, naming the source and the byte (issue 17).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/json_read.hpp"

namespace helix {
namespace {

std::string nested_arrays(int depth) {
  const auto n = static_cast<std::size_t>(depth);
  return std::string(n, '[') + std::string(n, ']');
}

std::string nested_objects(int depth) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += "{\"a\":";
  s += "1";
  for (int i = 0; i < depth; ++i) s += "}";
  return s;
}

TEST(JsonRead, DepthUpToTheLimitParses) {
  EXPECT_EQ(first_too_deep(nested_arrays(kMaxJsonDepth)), std::string::npos);
  EXPECT_NO_THROW(parse_json(nested_arrays(kMaxJsonDepth), "a.json"));
  EXPECT_NO_THROW(parse_json(nested_objects(kMaxJsonDepth), "a.json"));
}

TEST(JsonRead, DeeperIsAnInputErrorNamingSourceByteAndDepth) {
  for (const int depth : {kMaxJsonDepth + 1, 1000, 100000, 1000000}) {
    for (const std::string& text :
         {nested_arrays(depth), nested_objects(depth), std::string(static_cast<std::size_t>(depth), '[')}) {
      try {
        parse_json(text, "deep.json", "scene file is ");
        ADD_FAILURE() << "depth " << depth << " accepted";
      } catch (const Error& e) {
        EXPECT_EQ(e.exit_code(), 3);
        // The byte where the 65th level opens.
        const auto at = static_cast<std::size_t>(text[0] == '[' ? kMaxJsonDepth : 5 * kMaxJsonDepth);
        EXPECT_EQ(e.where(), "deep.json: byte " + std::to_string(at));
        EXPECT_NE(std::string(e.what()).find("nested deeper than 64 levels"), std::string::npos)
            << e.what();
      }
    }
  }
}

TEST(JsonRead, BracketsInsideStringsAreNotNesting) {
  const std::string text = "[\"" + std::string(1000, '[') + "\\\"[{\"]";
  EXPECT_EQ(first_too_deep(text), std::string::npos);
  EXPECT_EQ(parse_json(text, "s.json").size(), 1u);
}

TEST(JsonRead, SyntaxAndNumberErrorsNameTheSourceAndKind) {
  try {
    parse_json("{\"a\": }", "p.json", "", ErrorKind::usage, 100);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_EQ(e.where(), "p.json: byte 106");
  }
  try {
    parse_json("[1e400]", "n.json");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 3);
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
}

}  // namespace
}  // namespace helix
