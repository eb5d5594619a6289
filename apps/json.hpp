#pragma once
// The little JSON ovaldem reads back (summary.json of a run, for the
// sweep's tables) and the quoting of the strings it writes.

#include <string>
#include <vector>

namespace ovaldem::app {

struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Json> array;
  // An object's members in the file's order: keys[k] names values[k]. (Two
  // vectors, not one of pairs: a pair of an incomplete Json is ill-formed,
  // which clang's libstdc++ checks refuse.)
  std::vector<std::string> keys;
  std::vector<Json> values;

  // The member `key` of an object, or nullptr.
  const Json* find(const std::string& key) const;
  // The member as a number, or `fallback` when absent or not a number.
  double number_or(const std::string& key, double fallback) const;
};

// Throws std::runtime_error "name:line: what" on malformed text.
Json parse_json(const std::string& text, const std::string& name);
// Reads and parses a file; throws naming it.
Json read_json(const std::string& path);

// `text` as a JSON string literal, quotes included.
std::string json_quote(const std::string& text);

}  // namespace ovaldem::app
