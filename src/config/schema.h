#pragma once
// The field registry behind the configuration. Each struct S lists its fields once, in
// SchemaOf<S>() (walk_config.cc): key, member pointer, allowed values, meaning. Parsing (with
// unknown-key, type and range errors), validation of structs built in code, serialization and
// equality all walk that one table, so adding a field is one member with its default plus one
// line in its schema. Internal to src/config: the public API is walk_config.h.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/settings.h"
#include "config/walk_config.h"

namespace lipwalk::config::schema {

// Where a value is, for messages: the source (file name), the key path ("command[1].t_s") and,
// when the value was read from YAML text, its line and column.
class Where {
 public:
  // Without marks, messages give no line and column (for text that is not a file).
  explicit Where(const std::string& source, bool with_marks = true)
      : source_(&source), with_marks_(with_marks) {}
  Where Key(const std::string& key, const YAML::Mark& mark) const;
  Where Index(std::size_t index, const YAML::Mark& mark) const;
  Where At(const YAML::Mark& mark) const;
  const std::string& path() const { return path_; }
  // Throws lipwalk::InputError("<source>:<line>:<column>: <path>: <problem>").
  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  const std::string* source_;
  bool with_marks_;
  std::string path_;
  YAML::Mark mark_ = YAML::Mark::null_mark();
};

// Scalar conversions. Each throws through where.Fail with "expected ..., got ..." on a wrong
// type; quoted scalars are strings, never numbers or booleans.
double DecodeNumber(const YAML::Node& node, const Where& where);
struct Integer {
  bool negative = false;
  std::uint64_t magnitude = 0;
};
Integer DecodeInteger(const YAML::Node& node, const Where& where);
bool DecodeBool(const YAML::Node& node, const Where& where);
std::string DecodeString(const YAML::Node& node, const Where& where);
// The scalar text of a node that must be a plain enum name.
std::string DecodeName(const YAML::Node& node, const Where& where);
// "a list", "a mapping", "\"abc\"", ... for "got ..." in messages.
std::string Describe(const YAML::Node& node);

using settings::FormatNumber;
// A double-quoted YAML string that parses back to exactly this text.
std::string QuoteYaml(const std::string& text);
std::string Join(const std::vector<std::string>& items, const std::string& separator);
// The problem text for an unknown key: a suggestion when one is close, and the allowed keys.
std::string UnknownKey(const std::string& key, const std::string& section,
                       const std::vector<std::string>& allowed);

using settings::Closed;
using settings::OpenClosed;
using settings::Range;

// How a struct is written: one key per line, or inline as {key: value, ...}.
enum class Style { kBlock, kFlow };

template <class S>
struct Field {
  std::string key;
  std::string doc;      // meaning (the unit is in the key's suffix)
  std::string allowed;  // "[0.2, 0.6]", "one of a | b", empty when anything goes
  bool required = false;
  // Converts, checks and stores the value of this key; where points at the value.
  std::function<void(const YAML::Node&, const Where&, S&)> parse;
  // Checks the value already in S (built or edited in code).
  std::function<void(const S&, const Where&)> check;
  // The value as inline YAML.
  std::function<std::string(const S&)> flow;
  // For values written over several lines (block sections, lists): everything after "key:",
  // including the comment and the final newline. Unset: " <flow>  # comment".
  std::function<void(const S&, int indent, const std::string& comment, std::string&)> write;
  std::function<bool(const S&, const S&)> equal;
  // For sections: appends the keys inside (ListKeys); unset for a key that is one value.
  std::function<void(const S&, const std::string& path, std::vector<KeyInfo>&)> list_keys;

  // A key that must be given (list items, where a default would be a trap, like t_s).
  Field Required() && {
    required = true;
    return std::move(*this);
  }
  Field& Required() & {
    required = true;
    return *this;
  }
};

// A rule across fields of one struct, reported at `key`.
template <class S>
struct Invariant {
  std::string key;
  std::function<bool(const S&)> holds;
  std::string problem;
};

template <class S>
struct Schema {
  Schema(Style style_, std::vector<Field<S>> fields_, std::vector<Invariant<S>> invariants_ = {})
      : style(style_), fields(std::move(fields_)), invariants(std::move(invariants_)) {}

  Style style;
  std::vector<Field<S>> fields;
  std::vector<Invariant<S>> invariants;

  const Field<S>* Find(const std::string& key) const {
    for (const Field<S>& field : fields) {
      if (field.key == key) return &field;
    }
    return nullptr;
  }
  std::vector<std::string> Keys() const {
    std::vector<std::string> keys;
    for (const Field<S>& field : fields) keys.push_back(field.key);
    return keys;
  }
};

// Built once per struct from its static Describe() (end of this file).
template <class S>
const Schema<S>& SchemaOf();

// Where each key of a parsed mapping was, to point later messages (order, invariants) at it.
using KeyMarks = std::vector<std::pair<std::string, YAML::Mark>>;
inline bool Contains(const KeyMarks& marks, const std::string& key) {
  return std::any_of(marks.begin(), marks.end(),
                     [&](const auto& seen) { return seen.first == key; });
}
inline YAML::Mark MarkOf(const KeyMarks& marks, const std::string& key) {
  for (const auto& [name, mark] : marks) {
    if (name == key) return mark;
  }
  return YAML::Mark::null_mark();
}

// ---- The walks over a schema ----

template <class S>
void CheckInvariants(const S& value, const Where& where, const KeyMarks& marks) {
  for (const Invariant<S>& invariant : SchemaOf<S>().invariants) {
    if (!invariant.holds(value)) {
      const Field<S>* field = SchemaOf<S>().Find(invariant.key);
      const std::string got = field ? " (got " + field->flow(value) + ")" : "";
      where.Key(invariant.key, MarkOf(marks, invariant.key)).Fail(invariant.problem + got);
    }
  }
}

// Reads a mapping into `out`: keys it does not name keep the value `out` had.
template <class S>
KeyMarks ParseStruct(const YAML::Node& node, const Where& where, S& out) {
  const Schema<S>& schema = SchemaOf<S>();
  KeyMarks marks;
  if (!node.IsNull()) {  // `gait:` with nothing after it is an empty section
    if (!node.IsMap()) {
      where.Fail("expected a mapping with the keys " + Join(schema.Keys(), ", ") + ", got " +
                 Describe(node));
    }
    for (const auto& entry : node) {
      const YAML::Node& key_node = entry.first;
      if (!key_node.IsScalar()) {
        where.At(key_node.Mark()).Fail("a key must be a plain name, got " + Describe(key_node));
      }
      const std::string& key = key_node.Scalar();
      const Where at_key = where.Key(key, key_node.Mark());
      const Field<S>* field = schema.Find(key);
      if (field == nullptr) at_key.Fail(UnknownKey(key, where.path(), schema.Keys()));
      if (Contains(marks, key)) {
        const YAML::Mark first = MarkOf(marks, key);
        at_key.Fail("duplicate key" +
                    (first.is_null() ? std::string()
                                     : " (first at line " + std::to_string(first.line + 1) + ")"));
      }
      marks.emplace_back(key, key_node.Mark());
      field->parse(entry.second, where.Key(key, entry.second.Mark()), out);
    }
  }
  for (const Field<S>& field : schema.fields) {
    if (field.required && !Contains(marks, field.key)) {
      where.Fail("missing the key " + field.key + " (" + field.doc + ")");
    }
  }
  CheckInvariants(out, where, marks);
  return marks;
}

template <class S>
void CheckStruct(const S& value, const Where& where) {
  for (const Field<S>& field : SchemaOf<S>().fields) {
    field.check(value, where.Key(field.key, YAML::Mark::null_mark()));
  }
  CheckInvariants(value, where, {});
}

template <class S>
bool EqualStruct(const S& a, const S& b) {
  for (const Field<S>& field : SchemaOf<S>().fields) {
    if (!field.equal(a, b)) return false;
  }
  return true;
}

template <class S>
void ListKeys(const S& value, const std::string& prefix, std::vector<KeyInfo>& keys) {
  for (const Field<S>& field : SchemaOf<S>().fields) {
    const std::string path = prefix.empty() ? field.key : prefix + "." + field.key;
    if (field.list_keys) {
      field.list_keys(value, path, keys);
    } else {
      keys.push_back({path, field.allowed, field.doc, field.flow(value)});
    }
  }
}

template <class S>
std::string FlowStruct(const S& value) {
  std::vector<std::string> items;
  for (const Field<S>& field : SchemaOf<S>().fields) {
    items.push_back(field.key + ": " + field.flow(value));
  }
  return "{" + Join(items, ", ") + "}";
}

std::string Comment(const std::string& doc, const std::string& allowed);
// Appends text, then the comment (aligned where the line allows) and a newline.
void AppendLine(const std::string& text, const std::string& comment, std::string& out);

template <class S>
void WriteBlockStruct(const S& value, int indent, std::string& out) {
  for (const Field<S>& field : SchemaOf<S>().fields) {
    const std::string head = std::string(indent, ' ') + field.key + ":";
    const std::string comment = Comment(field.doc, field.allowed);
    if (field.write) {
      out += head;
      field.write(value, indent, comment, out);
    } else {
      AppendLine(head + " " + field.flow(value), comment, out);
    }
  }
}

// ---- Field kinds ----

template <class S>
Field<S> Number(std::string key, double S::*member, Range range, std::string doc) {
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.allowed = range.ToString();
  field.parse = [member, range](const YAML::Node& node, const Where& where, S& out) {
    const double value = DecodeNumber(node, where);
    if (!range.Contains(value)) where.Fail(node.Scalar() + " is out of range " + range.ToString());
    out.*member = value;
  };
  field.check = [member, range](const S& value, const Where& where) {
    if (!range.Contains(value.*member)) {
      where.Fail(FormatNumber(value.*member) + " is out of range " + range.ToString());
    }
  };
  field.flow = [member](const S& value) { return FormatNumber(value.*member); };
  field.equal = [member](const S& a, const S& b) { return a.*member == b.*member; };
  return field;
}

// Converts a parsed integer to T when it is in [lo, hi].
template <class T>
bool IntegerInRange(const Integer& parsed, T lo, T hi, T* out) {
  static_assert(std::is_integral_v<T> && sizeof(T) <= sizeof(std::int64_t));
  if (parsed.negative && parsed.magnitude != 0) {
    if constexpr (std::is_unsigned_v<T>) {
      return false;
    } else {
      const std::uint64_t lowest_magnitude =
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) + 1;
      if (parsed.magnitude > lowest_magnitude) return false;
      const std::int64_t value = parsed.magnitude == lowest_magnitude
                                     ? std::numeric_limits<std::int64_t>::min()
                                     : -static_cast<std::int64_t>(parsed.magnitude);
      if (value < static_cast<std::int64_t>(lo) || value > static_cast<std::int64_t>(hi)) {
        return false;
      }
      *out = static_cast<T>(value);
      return true;
    }
  }
  if constexpr (std::is_signed_v<T>) {
    if (hi < 0) return false;
  }
  if (parsed.magnitude > static_cast<std::uint64_t>(hi)) return false;
  const T value = static_cast<T>(parsed.magnitude);
  if (!(value >= lo)) return false;
  *out = value;
  return true;
}

template <class S, class T>
Field<S> Int(std::string key, T S::*member, std::common_type_t<T> lo, std::common_type_t<T> hi,
             std::string doc) {
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.allowed = hi == std::numeric_limits<T>::max()
                      ? "integer >= " + std::to_string(lo)
                      : "integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const std::string allowed = field.allowed;
  field.parse = [member, lo, hi, allowed](const YAML::Node& node, const Where& where, S& out) {
    T value{};
    if (!IntegerInRange(DecodeInteger(node, where), lo, hi, &value)) {
      where.Fail(node.Scalar() + " is out of range: " + allowed);
    }
    out.*member = value;
  };
  field.check = [member, lo, hi, allowed](const S& value, const Where& where) {
    if (value.*member < lo || value.*member > hi) {
      where.Fail(std::to_string(value.*member) + " is out of range: " + allowed);
    }
  };
  field.flow = [member](const S& value) { return std::to_string(value.*member); };
  field.equal = [member](const S& a, const S& b) { return a.*member == b.*member; };
  return field;
}

template <class S>
Field<S> Flag(std::string key, bool S::*member, std::string doc) {
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.allowed = "true | false";
  field.parse = [member](const YAML::Node& node, const Where& where, S& out) {
    out.*member = DecodeBool(node, where);
  };
  field.check = [](const S&, const Where&) {};
  field.flow = [member](const S& value) { return std::string(value.*member ? "true" : "false"); };
  field.equal = [member](const S& a, const S& b) { return a.*member == b.*member; };
  return field;
}

template <class S>
Field<S> Text(std::string key, std::string S::*member, std::string doc) {
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.parse = [member](const YAML::Node& node, const Where& where, S& out) {
    out.*member = DecodeString(node, where);
  };
  field.check = [](const S&, const Where&) {};
  field.flow = [member](const S& value) { return QuoteYaml(value.*member); };
  field.equal = [member](const S& a, const S& b) { return a.*member == b.*member; };
  return field;
}

using settings::Names;

template <class E>
std::string NameOf(const Names<E>& names, E value) {
  for (const auto& [name, candidate] : names) {
    if (candidate == value) return name;
  }
  return "<invalid>";
}

template <class S, class E>
Field<S> Choice(std::string key, E S::*member, Names<E> names, std::string doc) {
  std::vector<std::string> allowed;
  for (const auto& entry : names) allowed.push_back(entry.first);
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.allowed = "one of " + Join(allowed, " | ");
  field.parse = [member, names, allowed](const YAML::Node& node, const Where& where, S& out) {
    const std::string name = DecodeName(node, where);
    for (const auto& [candidate, value] : names) {
      if (candidate == name) {
        out.*member = value;
        return;
      }
    }
    where.Fail("unknown value " + QuoteYaml(name) + "; allowed: " + Join(allowed, ", "));
  };
  field.check = [member, names, allowed](const S& value, const Where& where) {
    for (const auto& entry : names) {
      if (entry.second == value.*member) return;
    }
    where.Fail("invalid value " + std::to_string(static_cast<long long>(value.*member)) +
               "; allowed: " + Join(allowed, ", "));
  };
  field.flow = [member, names](const S& value) { return NameOf(names, value.*member); };
  field.equal = [member](const S& a, const S& b) { return a.*member == b.*member; };
  return field;
}

// A fixed number of numbers, each in `range`: [x, y, z].
template <class S, std::size_t N>
Field<S> Numbers(std::string key, std::array<double, N> S::*member, Range range, std::string doc) {
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.allowed = std::to_string(N) + " numbers, each in " + range.ToString();
  field.parse = [member, range](const YAML::Node& node, const Where& where, S& out) {
    if (!node.IsSequence() || node.size() != N) {
      where.Fail("expected a list of " + std::to_string(N) + " numbers, got " +
                 (node.IsSequence() ? "a list of " + std::to_string(node.size()) : Describe(node)));
    }
    std::array<double, N> values{};
    std::size_t i = 0;
    for (const YAML::Node& item : node) {
      const Where at = where.Index(i, item.Mark());
      values[i] = DecodeNumber(item, at);
      if (!range.Contains(values[i])) {
        at.Fail(item.Scalar() + " is out of range " + range.ToString());
      }
      ++i;
    }
    out.*member = values;
  };
  field.check = [member, range](const S& value, const Where& where) {
    for (std::size_t i = 0; i < N; ++i) {
      if (!range.Contains((value.*member)[i])) {
        where.Index(i, YAML::Mark::null_mark())
            .Fail(FormatNumber((value.*member)[i]) + " is out of range " + range.ToString());
      }
    }
  };
  field.flow = [member](const S& value) {
    std::vector<std::string> items;
    for (double x : value.*member) items.push_back(FormatNumber(x));
    return "[" + Join(items, ", ") + "]";
  };
  field.equal = [member](const S& a, const S& b) { return a.*member == b.*member; };
  return field;
}

// A nested struct with its own schema.
template <class S, class T>
Field<S> Section(std::string key, T S::*member, std::string doc) {
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.parse = [member](const YAML::Node& node, const Where& where, S& out) {
    ParseStruct(node, where, out.*member);
  };
  field.check = [member](const S& value, const Where& where) { CheckStruct(value.*member, where); };
  field.flow = [member](const S& value) { return FlowStruct(value.*member); };
  if (SchemaOf<T>().style == Style::kBlock) {
    field.write = [member](const S& value, int indent, const std::string& comment,
                           std::string& out) {
      AppendLine("", comment, out);
      WriteBlockStruct(value.*member, indent + 2, out);
    };
  }
  field.equal = [member](const S& a, const S& b) { return EqualStruct(a.*member, b.*member); };
  field.list_keys = [member](const S& value, const std::string& path, std::vector<KeyInfo>& keys) {
    ListKeys(value.*member, path, keys);
  };
  return field;
}

// A rule between consecutive list items (a schedule sorted by time): `violation` returns the
// problem, or an empty string when `before` may come before `after`; reported at item.key.
template <class T>
struct Order {
  std::string key;
  std::function<std::string(const T& before, const T& after)> violation;
};

template <class T>
Order<T> StrictlyIncreasing(const std::string& key, double T::*member) {
  return {key, [key, member](const T& before, const T& after) {
            if (after.*member > before.*member) return std::string();
            return "the list must be sorted by " + key + " (strictly increasing), but " +
                   FormatNumber(after.*member) + " comes after " + FormatNumber(before.*member);
          }};
}

// The default-constructed S, built once.
template <class S>
const S& Defaults() {
  static const S defaults;
  return defaults;
}

// A list of structs, each written inline. An empty or missing list is the default list.
template <class S, class T>
Field<S> List(std::string key, std::vector<T> S::*member, std::string doc, Order<T> order = {}) {
  Field<S> field;
  field.key = std::move(key);
  field.doc = std::move(doc);
  field.allowed = "a list of {" + Join(SchemaOf<T>().Keys(), ", ") + "}";
  field.parse = [member, order](const YAML::Node& node, const Where& where, S& out) {
    if (node.IsNull() || (node.IsSequence() && node.size() == 0)) {
      out.*member = Defaults<S>().*member;
      return;
    }
    if (!node.IsSequence()) where.Fail("expected a list, got " + Describe(node));
    std::vector<T> items;
    std::size_t i = 0;
    for (const YAML::Node& item_node : node) {
      const Where at = where.Index(i, item_node.Mark());
      T item{};
      const KeyMarks marks = ParseStruct(item_node, at, item);
      if (!items.empty() && order.violation) {
        const std::string problem = order.violation(items.back(), item);
        if (!problem.empty()) at.Key(order.key, MarkOf(marks, order.key)).Fail(problem);
      }
      items.push_back(std::move(item));
      ++i;
    }
    out.*member = std::move(items);
  };
  field.check = [member, order](const S& value, const Where& where) {
    const std::vector<T>& items = value.*member;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Where at = where.Index(i, YAML::Mark::null_mark());
      CheckStruct(items[i], at);
      if (i > 0 && order.violation) {
        const std::string problem = order.violation(items[i - 1], items[i]);
        if (!problem.empty()) at.Key(order.key, YAML::Mark::null_mark()).Fail(problem);
      }
    }
  };
  field.flow = [member](const S& value) {
    std::vector<std::string> items;
    for (const T& item : value.*member) items.push_back(FlowStruct(item));
    return "[" + Join(items, ", ") + "]";
  };
  // The item keys are on every item line, so the comment is the doc alone.
  field.write = [member, comment = field.doc](const S& value, int indent, const std::string&,
                                              std::string& out) {
    if ((value.*member).empty()) {
      AppendLine(" []", comment, out);
      return;
    }
    AppendLine("", comment, out);
    for (const T& item : value.*member) {
      out += std::string(indent + 2, ' ') + "- " + FlowStruct(item) + "\n";
    }
  };
  field.equal = [member](const S& a, const S& b) {
    const std::vector<T>& x = a.*member;
    const std::vector<T>& y = b.*member;
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!EqualStruct(x[i], y[i])) return false;
    }
    return true;
  };
  return field;
}

// ---- The builder a struct's Describe() fills ----

// Member pointers of a base class (WalkConfig's controller sections are those of its base
// control::WalkingSettings) convert to members of S.
template <class S>
class Fields {
 public:
  template <class B>
  Field<S>& Number(std::string key, double B::*member, Range range, std::string doc) {
    return Add(schema::Number<S>(std::move(key), Own(member), range, std::move(doc)));
  }
  template <class B, class T>
  Field<S>& Int(std::string key, T B::*member, std::common_type_t<T> lo, std::common_type_t<T> hi,
                std::string doc) {
    return Add(schema::Int<S, T>(std::move(key), Own(member), lo, hi, std::move(doc)));
  }
  template <class B>
  Field<S>& Flag(std::string key, bool B::*member, std::string doc) {
    return Add(schema::Flag<S>(std::move(key), Own(member), std::move(doc)));
  }
  template <class B>
  Field<S>& Text(std::string key, std::string B::*member, std::string doc) {
    return Add(schema::Text<S>(std::move(key), Own(member), std::move(doc)));
  }
  template <class B, class E>
  Field<S>& Choice(std::string key, E B::*member, Names<E> names, std::string doc) {
    return Add(schema::Choice<S, E>(std::move(key), Own(member), std::move(names), std::move(doc)));
  }
  template <class B, std::size_t N>
  Field<S>& Numbers(std::string key, std::array<double, N> B::*member, Range range,
                    std::string doc) {
    return Add(schema::Numbers<S, N>(std::move(key), Own(member), range, std::move(doc)));
  }
  template <class B, class T>
  Field<S>& Section(std::string key, T B::*member, std::string doc) {
    return Add(schema::Section<S, T>(std::move(key), Own(member), std::move(doc)));
  }
  template <class B, class T>
  Field<S>& List(std::string key, std::vector<T> B::*member, std::string doc, Order<T> order = {}) {
    return Add(schema::List<S, T>(std::move(key), Own(member), std::move(doc), std::move(order)));
  }
  // A rule across fields, reported at `key`.
  void Invariant(std::string key, std::function<bool(const S&)> holds, std::string problem) {
    invariants_.push_back({std::move(key), std::move(holds), std::move(problem)});
  }
  // Written inline as {key: value, ...} instead of one key per line.
  void Flow() { style_ = Style::kFlow; }

  Schema<S> Build() && { return Schema<S>(style_, std::move(fields_), std::move(invariants_)); }

 private:
  template <class T, class B>
  static T S::*Own(T B::*member) {
    static_assert(std::is_base_of_v<B, S>, "a field must be a member of the struct or its base");
    return member;
  }
  Field<S>& Add(Field<S> field) {
    fields_.push_back(std::move(field));
    return fields_.back();
  }

  Style style_ = Style::kBlock;
  std::vector<Field<S>> fields_;
  std::vector<schema::Invariant<S>> invariants_;
};

template <class S>
const Schema<S>& SchemaOf() {
  static const Schema<S> schema = [] {
    Fields<S> fields;
    S::Describe(fields);
    return std::move(fields).Build();
  }();
  return schema;
}

}  // namespace lipwalk::config::schema
