#pragma once
// Option keys declared once. An options struct lists its keys beside its fields, as Drake's
// Serialize does: for each, the leaf name, the member, the range (or, for an enum, the names of
// options/enum_names.h) and a one-line doc. Reading, writing, checking and listing the options all
// iterate over that list, so no key can be known to one of them and missed by another, and
// checkRanges() is the one range check.
//
// A struct of keys declares
//   static constexpr const char* kSection = "nmpc";          // the keys' dotted prefix
//   static const std::vector<options::Key<Self>>& keys();
// and its full key names are "<kSection>.<leaf>" ("<leaf>" for an empty section).
// No YAML here: the tracking and guidance libraries declare their keys with it too.
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "options/enum_names.h"
#include "options/option_error.h"

namespace standoff::options {

// Shortest text that reads back as the same double (0.1, not 0.10000000000000001); infinities
// as YAML spells them.
inline std::string formatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// An interval of accepted values, each end closed or open.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
  bool unbounded() const { return std::isinf(min) && std::isinf(max); }
  std::string text() const {
    return std::string(min_open ? "(" : "[") + formatNumber(min) + ", " + formatNumber(max) +
           (max_open ? ")" : "]");
  }
};
// [a, b]
constexpr Range closed(double a, double b) { return Range{a, b, false, false}; }
// (a, b]
constexpr Range leftOpen(double a, double b) { return Range{a, b, true, false}; }
// [a, b)
constexpr Range rightOpen(double a, double b) { return Range{a, b, false, true}; }
// [a, inf]
constexpr Range atLeast(double a) {
  return Range{a, std::numeric_limits<double>::infinity(), false, false};
}
// (a, inf]
constexpr Range above(double a) {
  return Range{a, std::numeric_limits<double>::infinity(), true, false};
}

// An enum member, reached through its names table: read and written as its name.
template <class S>
struct EnumField {
  std::function<const char*(const S&)> name;                              // "?" outside the table
  std::function<void(S&, const std::string&, const std::string&)> parse;  // (s, key, text)
  std::string choices;                                                    // "a, b, c"
};

template <class S>
using Field = std::variant<double S::*, int S::*, bool S::*, std::string S::*,
                           std::vector<double> S::*, EnumField<S>>;

// One key of options struct S. A list's range applies to each of its values.
template <class S>
struct Key {
  template <class M>
  Key(const char* leaf, M S::*member, Range accepted = {}, const char* help = "")
      : name(leaf), range(accepted), doc(help) {
    if constexpr (std::is_enum_v<M>) {
      field = EnumField<S>{[member](const S& s) { return enumToString(s.*member); },
                           [member](S& s, const std::string& key, const std::string& text) {
                             s.*member = parseEnum<M>(key, text);
                           },
                           enumChoices<M>()};
    } else {
      field = member;
    }
  }
  template <class M>
  Key(const char* leaf, M S::*member, const char* help) : Key(leaf, member, Range{}, help) {}

  const char* name;  // the leaf: "horizon" of "nmpc.horizon"
  Field<S> field;
  Range range;
  const char* doc;
};

// The full dotted name of a key of S.
template <class S>
std::string keyName(const Key<S>& key) {
  const std::string section = S::kSection;
  return section.empty() ? key.name : section + "." + key.name;
}

template <class S>
const Key<S>* findKey(const std::string& leaf) {
  for (const Key<S>& k : S::keys())
    if (leaf == k.name) return &k;
  return nullptr;
}

// Every key of `s` within its range (each value of a list, which must not be empty; an enum
// within its table); throws OptionError naming the first key that is not.
template <class S>
void checkRanges(const S& s) {
  for (const Key<S>& key : S::keys()) {
    const std::string name = keyName(key);
    auto check = [&](double v) {
      if (!key.range.contains(v))
        throw OptionError("'" + name + "' = " + formatNumber(v) + " is out of range " +
                          key.range.text());
    };
    std::visit(
        [&](const auto& field) {
          using F = std::decay_t<decltype(field)>;
          if constexpr (std::is_same_v<F, double S::*> || std::is_same_v<F, int S::*>) {
            check(static_cast<double>(s.*field));
          } else if constexpr (std::is_same_v<F, std::vector<double> S::*>) {
            if ((s.*field).empty()) throw OptionError("'" + name + "' needs at least one value");
            for (double v : s.*field) check(v);
          } else if constexpr (std::is_same_v<F, EnumField<S>>) {
            if (std::string(field.name(s)) == "?")
              throw OptionError("'" + name + "' is not one of: " + field.choices);
          }
        },
        key.field);
  }
}

// The value of a key as text: numbers shortest, lists as [a, b], text quoted, enums by name.
template <class S>
std::string valueText(const S& s, const Key<S>& key) {
  return std::visit(
      [&](const auto& field) -> std::string {
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, double S::*>) {
          return formatNumber(s.*field);
        } else if constexpr (std::is_same_v<F, int S::*>) {
          return std::to_string(s.*field);
        } else if constexpr (std::is_same_v<F, bool S::*>) {
          return s.*field ? "true" : "false";
        } else if constexpr (std::is_same_v<F, std::string S::*>) {
          return "\"" + s.*field + "\"";
        } else if constexpr (std::is_same_v<F, std::vector<double> S::*>) {
          std::string list;
          for (double v : s.*field) list += (list.empty() ? "" : ", ") + formatNumber(v);
          return "[" + list + "]";
        } else {
          return field.name(s);
        }
      },
      key.field);
}

// What a key accepts, in words: "[1, 32]", "one of: a, b", "true or false", "text",
// "list of (0, 90]".
template <class S>
std::string acceptedText(const Key<S>& key) {
  return std::visit(
      [&](const auto& field) -> std::string {
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, bool S::*>) {
          return "true or false";
        } else if constexpr (std::is_same_v<F, std::string S::*>) {
          return "text";
        } else if constexpr (std::is_same_v<F, std::vector<double> S::*>) {
          return "list of " + key.range.text();
        } else if constexpr (std::is_same_v<F, EnumField<S>>) {
          return "one of: " + field.choices;
        } else {
          return key.range.text();
        }
      },
      key.field);
}

}  // namespace standoff::options
