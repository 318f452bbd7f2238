// CF time coordinates as dates (CF conventions 4.4): "hours since
// 1900-01-01 00:00:0.0" and a value become "1911-10-06 12:00".
#pragma once

#include <string>

namespace refsplat {

// The date and time of `value` in `units` ("<unit> since <date>[ <time>]",
// unit seconds, minutes, hours or days) for the standard, gregorian or
// proleptic_gregorian calendar (dates from 1583 on). Anything else (other
// calendars, other units, no units) gives the number, with its units.
std::string cf_time_string(double value, const std::string& units, const std::string& calendar = "");

}  // namespace refsplat
