#include "io/cf_time.h"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdint>

namespace refsplat {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Days from 1970-01-01 to y-m-d in the proleptic Gregorian calendar (the
// civil-from-days algorithm, inverted).
int64_t days_from_civil(int64_t y, int m, int d) {
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const int64_t yoe = y - era * 400;
  const int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

void civil_from_days(int64_t z, int64_t& y, int& m, int& d) {
  z += 719468;
  const int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const int64_t doe = z - era * 146097;
  const int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const int64_t mp = (5 * doy + 2) / 153;
  d = int(doy - (153 * mp + 2) / 5 + 1);
  m = int(mp < 10 ? mp + 3 : mp - 9);
  y = yoe + era * 400 + (m <= 2);
}

}  // namespace

std::string cf_time_string(double value, const std::string& units, const std::string& calendar) {
  const std::string raw = units.empty() ? fmt::format("{:g}", value) : fmt::format("{:g} {}", value, units);
  const std::string cal = lower(calendar);
  if (!cal.empty() && cal != "standard" && cal != "gregorian" && cal != "proleptic_gregorian") return raw;
  const std::string u = lower(units);
  const size_t since = u.find(" since ");
  if (since == std::string::npos || !std::isfinite(value)) return raw;
  const std::string unit = u.substr(0, since);
  double scale;
  if (unit == "seconds" || unit == "second" || unit == "s" || unit == "sec")
    scale = 1;
  else if (unit == "minutes" || unit == "minute" || unit == "min")
    scale = 60;
  else if (unit == "hours" || unit == "hour" || unit == "h" || unit == "hr")
    scale = 3600;
  else if (unit == "days" || unit == "day" || unit == "d")
    scale = 86400;
  else
    return raw;
  int y = 0, mo = 0, d = 0, hh = 0, mm = 0;
  double ss = 0;
  const std::string date = u.substr(since + 7);
  const int got = std::sscanf(date.c_str(), "%d-%d-%d%*[ t]%d:%d:%lf", &y, &mo, &d, &hh, &mm, &ss);
  if (got < 3 || y < 1583 || mo < 1 || mo > 12 || d < 1 || d > 31) return raw;
  const double base = double(days_from_civil(y, mo, d)) * 86400 + hh * 3600.0 + mm * 60.0 + ss;
  const double t = base + value * scale;
  if (!(std::fabs(t) < 1e15)) return raw;
  const double whole = std::floor(t + 0.5);  // to the second
  int64_t days = int64_t(std::floor(whole / 86400));
  int64_t sec = int64_t(whole) - days * 86400;
  int64_t yy;
  int m2, d2;
  civil_from_days(days, yy, m2, d2);
  if (yy < 1583) return raw;
  const int h2 = int(sec / 3600), mi2 = int(sec / 60 % 60), s2 = int(sec % 60);
  return s2 == 0 ? fmt::format("{:04d}-{:02d}-{:02d} {:02d}:{:02d}", yy, m2, d2, h2, mi2)
                 : fmt::format("{:04d}-{:02d}-{:02d} {:02d}:{:02d}:{:02d}", yy, m2, d2, h2, mi2, s2);
}

}  // namespace refsplat
