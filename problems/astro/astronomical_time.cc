#include "ocplab/problems/astro/astronomical_time.h"

#include <cmath>
#include <numbers>
#include <string>

#include "ocplab/core/error.h"

namespace ocplab::problems::astro {
namespace {

void CheckField(const char* field, double value, double low, double high) {
  if (!(value >= low && value <= high)) {
    throw InvalidInput(field, FormatNumber(value),
                       "[" + FormatNumber(low) + ", " + FormatNumber(high) + "]");
  }
}

}  // namespace

double JulianDate(const CalendarEpoch& epoch) {
  CheckField("year", epoch.year, 1901, 2099);
  CheckField("month", epoch.month, 1, 12);
  CheckField("day", epoch.day, 1, 31);
  CheckField("hour", epoch.hour, 0, 23);
  CheckField("minute", epoch.minute, 0, 59);
  CheckField("second", epoch.second, 0.0, 60.999999);
  const int y = epoch.year;
  const int m = epoch.month;
  const double day_number = 367.0 * y - std::floor(7.0 * (y + std::floor((m + 9) / 12.0)) / 4.0) +
                            std::floor(275.0 * m / 9.0) + epoch.day + 1721013.5;
  const double fraction = ((epoch.second / 60.0 + epoch.minute) / 60.0 + epoch.hour) / 24.0;
  return day_number + fraction;
}

double JulianCenturiesSinceJ2000(double julian_date) {
  return (julian_date - kJulianDateJ2000) / 36525.0;
}

double GreenwichMeanSiderealAngle(double julian_date) {
  const double t = JulianCenturiesSinceJ2000(julian_date);
  const double seconds = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * t +
                         0.093104 * t * t - 6.2e-6 * t * t * t;
  const double turns = seconds / kSecondsPerDay;
  const double angle = 2.0 * std::numbers::pi * (turns - std::floor(turns));
  return angle;
}

}  // namespace ocplab::problems::astro
