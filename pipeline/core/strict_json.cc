#include "pipeline/core/strict_json.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"

namespace bifurc {

namespace {
using json = nlohmann::json;

// One open object or array while parsing.
struct Frame {
  bool object = false;
  size_t index = 0;          // arrays: the current element
  std::string key;           // objects: the current key
  std::set<std::string> seen;
};

std::string PathOf(const std::vector<Frame>& stack) {
  std::string p;
  for (const Frame& f : stack) {
    if (f.object) {
      if (!f.key.empty()) p += (p.empty() ? "" : ".") + Printable(f.key, 40);
    } else {
      p += "[" + std::to_string(f.index) + "]";
    }
  }
  return p.empty() ? "(top level)" : p;
}

// The word (letters, a leading '-') around byte `byte` (1-based, as json::parse_error counts) of text.
std::string LiteralAt(const std::string& text, size_t byte) {
  size_t end = std::min(byte, text.size());
  auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  size_t start = end;
  while (start > 0 && letter(text[start - 1])) --start;
  if (start > 0 && text[start - 1] == '-') --start;
  while (end < text.size() && letter(text[end])) ++end;
  return text.substr(start, end - start);
}

// An element of the innermost container ended.
void ElementDone(std::vector<Frame>* stack) {
  if (!stack->empty() && !stack->back().object) ++stack->back().index;
}
}  // namespace

json ParseJsonStrict(const std::string& text, const std::string& name) {
  std::vector<Frame> stack;
  const json::parser_callback_t check = [&](int depth, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start: {
        if (depth > 64) throw InputError(name + ": " + PathOf(stack) + ": nested deeper than 64 levels");
        Frame f;
        f.object = event == json::parse_event_t::object_start;
        stack.push_back(std::move(f));
        break;
      }
      case json::parse_event_t::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.seen.insert(f.key).second) throw InputError(name + ": " + PathOf(stack) + ": duplicate key");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        stack.pop_back();
        ElementDone(&stack);
        break;
      case json::parse_event_t::value:
        ElementDone(&stack);
        break;
    }
    return true;
  };
  try {
    return json::parse(text, check);
  } catch (const json::parse_error& e) {
    // NaN and infinities are no JSON numbers, but Python's json.dump writes them by default:
    // name the literal and where it is rather than the parser's "invalid literal".
    const std::string literal = LiteralAt(text, e.byte);
    if (literal == "NaN" || literal == "Infinity" || literal == "-Infinity")
      throw InputError(name + ": " + PathOf(stack) + ": " + literal +
                       " is not a JSON number (write finite numbers; Python: json.dump(..., allow_nan=False) "
                       "finds them)");
    throw InputError(name + ": invalid JSON: " + Printable(e.what(), 160));
  } catch (const json::exception& e) {
    throw InputError(name + ": invalid JSON: " + Printable(e.what(), 160));
  }
}

json ReadJsonFileStrict(const std::string& path, const std::string& what) {
  const std::string text = ReadTextFile(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path + ": empty file (expected " + what + ")");
  return ParseJsonStrict(text, path);
}

}  // namespace bifurc
