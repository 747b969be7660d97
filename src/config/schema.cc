#include "config/schema.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <system_error>

#include "common/error.h"

namespace lipwalk::config::schema {
namespace {

// A node written in quotes is a string, whatever it looks like: `duration_s: "60"` is a mistake
// we report rather than guess at. yaml-cpp tags quoted scalars "!" and plain ones "?".
bool IsQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string Truncated(const std::string& text, std::size_t max_chars) {
  return text.size() <= max_chars ? text : text.substr(0, max_chars) + "...";
}

enum class NumberText { kOk, kNotANumber, kUnrepresentable };

// YAML 1.2 core-schema floats and integers: [-+]?(.inf|.nan|digits[.digits][e[-+]digits]).
NumberText ParseNumber(std::string_view text, double* value) {
  bool negative = false;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  if (text == ".inf" || text == ".Inf" || text == ".INF") {
    *value = negative ? -HUGE_VAL : HUGE_VAL;
    return NumberText::kOk;
  }
  if (text == ".nan" || text == ".NaN" || text == ".NAN") {
    *value = std::nan("");
    return NumberText::kOk;
  }
  // from_chars also takes "inf", "nan" and "infinity", which YAML does not.
  if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '.')) {
    return NumberText::kNotANumber;
  }
  double parsed = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, parsed, std::chars_format::general);
  if (error == std::errc::result_out_of_range) return NumberText::kUnrepresentable;
  if (error != std::errc() || stop != end) return NumberText::kNotANumber;
  *value = negative ? -parsed : parsed;
  return NumberText::kOk;
}

// The edit distance between two keys, for "did you mean".
std::size_t Distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

Where Where::Key(const std::string& key, const YAML::Mark& mark) const {
  Where child = At(mark);
  const std::string name = Truncated(key, 60);  // a fuzzed key can be megabytes long
  child.path_ = path_.empty() ? name : path_ + "." + name;
  return child;
}

Where Where::Index(std::size_t index, const YAML::Mark& mark) const {
  Where child = At(mark);
  child.path_ = path_ + "[" + std::to_string(index) + "]";
  return child;
}

Where Where::At(const YAML::Mark& mark) const {
  Where moved = *this;
  moved.mark_ = with_marks_ ? mark : YAML::Mark::null_mark();
  return moved;
}

void Where::Fail(const std::string& problem) const {
  std::string message = *source_;
  if (!mark_.is_null()) {
    message += ":" + std::to_string(mark_.line + 1) + ":" + std::to_string(mark_.column + 1);
  }
  message += ": ";
  if (!path_.empty()) message += path_ + ": ";
  message += problem;
  // One line whatever the input held (a key with a newline in it, say).
  std::string line;
  for (const char c : message) {
    if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned char>(c));
      line += escape;
    } else {
      line += c;
    }
  }
  throw InputError(line);
}

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return (IsQuoted(node) ? "the string " : "") + QuoteYaml(Truncated(node.Scalar(), 60));
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

double DecodeNumber(const YAML::Node& node, const Where& where) {
  double value = 0.0;
  if (node.IsScalar() && !IsQuoted(node)) {
    switch (ParseNumber(node.Scalar(), &value)) {
      case NumberText::kOk: return value;
      case NumberText::kUnrepresentable:
        where.Fail(Truncated(node.Scalar(), 60) + " is too large or too small for a double");
      case NumberText::kNotANumber: break;
    }
  }
  where.Fail("expected a number, got " + Describe(node));
}

Integer DecodeInteger(const YAML::Node& node, const Where& where) {
  if (node.IsScalar() && !IsQuoted(node)) {
    std::string_view text = node.Scalar();
    Integer parsed;
    if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
      parsed.negative = text[0] == '-';
      text.remove_prefix(1);
    }
    if (!text.empty() && std::isdigit(static_cast<unsigned char>(text[0]))) {
      const char* end = text.data() + text.size();
      const auto [stop, error] = std::from_chars(text.data(), end, parsed.magnitude);
      if (error == std::errc::result_out_of_range && stop == end) {
        where.Fail(Truncated(node.Scalar(), 60) + " is too large for an integer");
      }
      if (error == std::errc() && stop == end) return parsed;
    }
  }
  where.Fail("expected an integer, got " + Describe(node));
}

bool DecodeBool(const YAML::Node& node, const Where& where) {
  if (node.IsScalar() && !IsQuoted(node)) {
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
  }
  where.Fail("expected true or false, got " + Describe(node));
}

std::string DecodeString(const YAML::Node& node, const Where& where) {
  if (node.IsNull()) return "";  // `model:` with nothing after it
  if (!node.IsScalar()) where.Fail("expected a string, got " + Describe(node));
  return node.Scalar();
}

std::string DecodeName(const YAML::Node& node, const Where& where) {
  if (!node.IsScalar()) where.Fail("expected a name, got " + Describe(node));
  return node.Scalar();
}

std::string QuoteYaml(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", byte);
      quoted += escape;
    } else {
      quoted += c;  // UTF-8 passes through
    }
  }
  return quoted + "\"";
}

std::string Join(const std::vector<std::string>& items, const std::string& separator) {
  std::string joined;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) joined += separator;
    joined += items[i];
  }
  return joined;
}

std::string UnknownKey(const std::string& key, const std::string& section,
                       const std::vector<std::string>& allowed) {
  std::string closest;
  std::size_t best = key.size() / 3 + 2;  // more edits than a third of the key: a different word
  for (const std::string& candidate : allowed) {
    const std::size_t distance = Distance(key, candidate);
    if (distance < best) {
      closest = candidate;
      best = distance;
    }
  }
  std::string problem = "unknown key";
  if (!closest.empty()) problem += " (did you mean " + closest + "?)";
  problem += section.empty() ? "; the top-level keys are: " : "; the keys of " + section + " are: ";
  return problem + Join(allowed, ", ");
}

std::string Comment(const std::string& doc, const std::string& allowed) {
  if (doc.empty()) return allowed;
  return allowed.empty() ? doc : doc + "; " + allowed;
}

void AppendLine(const std::string& text, const std::string& comment, std::string& out) {
  out += text;
  if (!comment.empty()) {
    constexpr std::size_t kCommentColumn = 36;
    const std::size_t line_start = out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1;
    const std::size_t length = out.size() - line_start;
    out += std::string(length < kCommentColumn ? kCommentColumn - length : 2, ' ');
    out += "# " + comment;
  }
  out += "\n";
}

}  // namespace lipwalk::config::schema
