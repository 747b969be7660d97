#pragma once
// The range check shared by the LIP stage's validators (template plant, H-LIP, footstep gains):
// one message format, "field = value is out of range: must be in [lo, hi] unit".

#include <sstream>
#include <string>

#include "common/error.h"

namespace lipwalk::lip {

inline void RequireInRange(const std::string& field, double value, double lo, double hi,
                           const char* unit) {
  if (!(value >= lo && value <= hi)) {  // written so that NaN fails too
    std::ostringstream message;
    message << field << " = " << value << " is out of range: must be in [" << lo << ", " << hi
            << "] " << unit;
    throw InputError(message.str());
  }
}

}  // namespace lipwalk::lip
