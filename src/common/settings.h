#pragma once
// The vocabulary a stage's settings struct uses to declare its fields once. Each settings struct
// has a static `Describe(Fields& f)` that names every member with its YAML key, allowed values
// and meaning, e.g.
//
//   struct GaitSettings {
//     double step_time_s = 0.3;  // the default is the member's initializer
//     template <class Fields>
//     static void Describe(Fields& f) {
//       f.Number("step_time_s", &GaitSettings::step_time_s, Closed(0.2, 0.6), "step duration T");
//     }
//   };
//
// src/config turns those declarations into the YAML reader (errors with file, line, key and
// range), the writer of the effective configuration, `--set`, the key listing and equality; the
// stage itself reads the plain members. No stage depends on YAML.

#include <string>
#include <utility>
#include <vector>

namespace lipwalk::settings {

// An interval of allowed numbers; NaN is never inside.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;
  bool Contains(double value) const {
    return (lo_open ? value > lo : value >= lo) && (hi_open ? value < hi : value <= hi);
  }
  std::string ToString() const;  // "(0, 3600]"
};
inline Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }

// The YAML names of an enum's values.
template <class E>
using Names = std::vector<std::pair<std::string, E>>;

// The shortest text that parses back to exactly this double.
std::string FormatNumber(double value);

}  // namespace lipwalk::settings
