#include "ocplab/problems/geo/impulse.h"

#include <cmath>

namespace ocplab::problems::geo {

GeoElements ApplyImpulse(const GeoElements& elements, double right_ascension_rad,
                         const Impulse& impulse) {
  const double a = elements.semi_major_axis_km;
  const double n = MeanMotion(a);
  const double na = n * a;
  const double c = std::cos(right_ascension_rad);
  const double s = std::sin(right_ascension_rad);
  GeoElements out = elements;
  out.semi_major_axis_km += 2.0 / n * impulse.along_track_km_s;
  out.e_c += (s * impulse.radial_km_s + 2.0 * c * impulse.along_track_km_s) / na;
  out.e_s += (-c * impulse.radial_km_s + 2.0 * s * impulse.along_track_km_s) / na;
  out.w_c += c * impulse.normal_km_s / na;
  out.w_s += s * impulse.normal_km_s / na;
  out.mean_longitude_rad += -2.0 / na * impulse.radial_km_s;
  return out;
}

}  // namespace ocplab::problems::geo
