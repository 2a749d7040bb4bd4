#pragma once
// An enum's names, declared once as a table beside the enum, from which both toString and parse
// are made: a value cannot be added to one and forgotten in the other, and a name that is not in
// the table is an error listing the choices, never a silent fallback to some default.
//
// Declare, in the enum's namespace (found by argument-dependent lookup):
//   inline constexpr options::EnumName<Shape> kShapeNames[] = {{Shape::Circle, "circle"}, ...};
//   constexpr const auto& enumNames(Shape) { return kShapeNames; }
#include <string>

#include "options/option_error.h"

namespace standoff::options {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

// The name of `value`; "?" for a value outside the table (a cast from an integer).
template <class E>
const char* enumToString(E value) {
  for (const EnumName<E>& n : enumNames(E{}))
    if (n.value == value) return n.name;
  return "?";
}

// "a, b, c": the names in the table's order.
template <class E>
std::string enumChoices() {
  std::string list;
  for (const EnumName<E>& n : enumNames(E{}))
    list += (list.empty() ? "" : ", ") + std::string(n.name);
  return list;
}

// The value called `text`; throws OptionError naming `key` and the choices otherwise.
template <class E>
E parseEnum(const std::string& key, const std::string& text) {
  for (const EnumName<E>& n : enumNames(E{}))
    if (text == n.name) return n.value;
  throw OptionError("'" + key + "' = '" + text + "' is not one of: " + enumChoices<E>());
}

}  // namespace standoff::options
