// Exponential atmosphere of Vallado, Fundamentals of Astrodynamics and Applications,
// Table 8-4 (3rd ed. 2007, p. 564; same values in the 4th ed. 2013), built from the U.S.
// Standard Atmosphere 1976 (0-25 km) and CIRA-72 (25-1000 km):
//
//   rho(h) = rho0_i exp(-(h - h0_i) / H_i)   [kg/m^3],   h0_i <= h < h0_{i+1}   [km]
//
// with 28 bands of base altitude h0_i, nominal density rho0_i and scale height H_i from
// 0 km to 1000 km; the last band (h0 = 1000 km) is used for every h >= 1000 km. h is the
// altitude above the spherical Earth. The band is chosen from the plain value of h, so
// within a band the density is smooth and Density<Jet> gives d rho/dh = -rho / H_i; the
// derivative jumps at band edges (the table itself is continuous to its 4 printed digits).
// Used for the formation-keeping scenario 2 of Mok et al. (2010), KSAS, whose orbit
// (a = 7500 km, e = 0.05) flies between about 750 and 1500 km, outside Kennewell's range;
// that paper does not name its density model.
#pragma once

#include <cmath>

#include "ocplab/core/dual_numbers.h"

namespace ocplab::problems::astro {

/// One row of Vallado's Table 8-4.
struct ExponentialAtmosphereBand {
  double base_altitude_km;       ///< h0 [km]
  double nominal_density_kg_m3;  ///< rho0 [kg/m^3]
  double scale_height_km;        ///< H [km]
};

/// Stateless, thread-safe exponential density model.
class ExponentialAtmosphere {
 public:
  /// Band used at altitude h_km [km]: the last row with h0 <= h_km (the first row below
  /// 0 km).
  static const ExponentialAtmosphereBand& BandAt(double h_km);

  /// Density [kg/m^3] at altitude h_km [km]; T is double or a (nested) ceres::Jet. No
  /// range check.
  template <typename T>
  T Density(const T& h_km) const {
    using std::exp;
    const ExponentialAtmosphereBand& band = BandAt(ValueOf(h_km));
    return band.nominal_density_kg_m3 * exp((band.base_altitude_km - h_km) / band.scale_height_km);
  }

  /// Density [kg/m^3]; throws std::out_of_range if h_km < 0 km (below the surface) or is
  /// not finite.
  double DensityChecked(double h_km) const;
};

}  // namespace ocplab::problems::astro
