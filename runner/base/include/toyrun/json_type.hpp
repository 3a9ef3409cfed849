// The kind of a JSON value in words, for messages that say what a field holds instead of what
// it should ("... is a string, not a number"): the export loader's and the report readers'.
// A template over the JSON type, so that base needs no JSON library.
#pragma once

namespace toyrun {

template <class Json>
const char* json_type_name(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  return "a value";
}

}  // namespace toyrun
