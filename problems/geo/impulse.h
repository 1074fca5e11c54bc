// Effect of an impulsive velocity change on the mean GEO elements (Kim et al. 2006, eq. 3,
// after Lee 2000), dV_r radial, dV_s along-track, dV_w orbit-normal, Lambda the right
// ascension of the satellite at the burn, n the mean motion:
//
//   da = (2/n) dV_s,
//   de_c = sin(Lambda)/(n a) dV_r + 2 cos(Lambda)/(n a) dV_s,
//   de_s = -cos(Lambda)/(n a) dV_r + 2 sin(Lambda)/(n a) dV_s,
//   dW_c = cos(Lambda)/(n a) dV_w,   dW_s = sin(Lambda)/(n a) dV_w,
//   dlambda = -2/(n a) dV_r.
//
// These are Gauss' variational equations linearised in e and i, so they hold to first
// order in dV and to relative O(e, i) in the coefficients. Lambda is taken as the mean
// right ascension L + theta_G at the burn (it differs from the true one by 2 e < 0.03 deg).
#pragma once

#include "ocplab/problems/geo/geo_elements.h"

namespace ocplab::problems::geo {

/// An impulse in the satellite's radial / along-track / orbit-normal frame [km/s].
struct Impulse {
  double radial_km_s = 0.0;
  double along_track_km_s = 0.0;
  double normal_km_s = 0.0;
};

/// Elements after the impulse at right ascension right_ascension_rad (eq. 3).
GeoElements ApplyImpulse(const GeoElements& elements, double right_ascension_rad,
                         const Impulse& impulse);

}  // namespace ocplab::problems::geo
