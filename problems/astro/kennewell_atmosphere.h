// Kennewell (1999) thermospheric density model, "Satellite Orbital Decay Calculations",
// IPS Radio and Space Services, Sydney; as printed in Park, Park, Kim, Choi (2008), "Fuel
// optimization for low Earth orbit maintenance", JASS, eqs. (3)-(6):
//
//   T    = 900 + 2.5 (F10.7 - 70) + 1.5 Ap     [K]       (3)  exospheric temperature
//   m(h) = 27 - 0.012 (h - 200)                [amu]     (4)  mean molecular mass
//   H(h) = T / m(h)                            [km]      (5)  scale height
//   rho  = 6e-10 exp(-(h - 175) / H(h))        [kg/m^3]  (6)  (the paper prints "kg m^3",
//                                                              a typo for kg/m^3)
// valid for 180 < h < 500 km; h is the altitude above the spherical Earth [km].
//
// Solar levels. The paper gives no F10.7/Ap for solar max/mean/min, only the densities at
// 400 km (Table 5): 7.112e-12, 3.653e-12, 1.388e-12 kg/m^3. At 400 km, m = 24.6 and
// rho = 6e-10 exp(-5535 / T), so the densities fix T alone: T = 5535 / ln(6e-10 / rho) =
// 1247.986, 1085.000, 912.002 K. Each is an integer to within what the 4-digit rounding of
// the printed density allows (+-0.02, +-0.03, +-0.05 K), so the paper evidently used
// T = 1248, 1085, 912 K. Only the combination 2.5 F10.7 + 1.5 Ap is identifiable; we hold
// Ap = 15 (a common nominal geomagnetic level) and solve F10.7 = 70 + (T - 922.5) / 2.5:
//
//   level   F10.7 [sfu]  Ap   T [K]   rho(400 km) [kg/m^3]   relative to Table 5
//   max     200.2        15   1248    7.112356e-12           +5.0e-5
//   mean    135.0        15   1085    3.652994e-12           -1.6e-6
//   min      65.8        15    912    1.387982e-12           -1.3e-5
//
// Any other (F10.7, Ap) with the same T gives identical densities at every altitude.
#pragma once

#include <cmath>
#include <string_view>

#include "ocplab/core/dual_numbers.h"

namespace ocplab::problems::astro {

/// Space-weather inputs of the Kennewell model; the defaults are the calibrated "mean".
struct SolarInputs {
  /// 10.7 cm solar radio flux [sfu = 1e-22 W m^-2 Hz^-1], valid [50, 400].
  double f107_sfu = 135.0;
  /// Daily planetary geomagnetic index Ap [-], valid [0, 400].
  double ap = 15.0;
};

/// Solar-activity levels of Park et al. (2008), Table 5.
enum class SolarActivity { kMax, kMean, kMin };

/// "max", "mean" or "min".
std::string_view ToString(SolarActivity activity);

/// Parses "max", "mean" or "min"; throws std::invalid_argument listing them otherwise.
SolarActivity SolarActivityFromName(std::string_view name);

/// Calibrated inputs of a level (table in the header comment).
SolarInputs SolarInputsOf(SolarActivity activity);

/// Calibrated inputs of the level named "max", "mean" or "min"; throws
/// std::invalid_argument listing the allowed names otherwise.
SolarInputs SolarInputsFromName(std::string_view name);

/// Immutable Kennewell density model for fixed solar inputs. Thread-safe.
class KennewellAtmosphere {
 public:
  static constexpr double kMinAltitudeKm = 180.0;
  static constexpr double kMaxAltitudeKm = 500.0;
  static constexpr double kMinF107 = 50.0;
  static constexpr double kMaxF107 = 400.0;
  static constexpr double kMinAp = 0.0;
  static constexpr double kMaxAp = 400.0;

  /// Throws std::invalid_argument naming the field, its value and the valid range when
  /// F10.7 is outside [50, 400] sfu or Ap outside [0, 400].
  explicit KennewellAtmosphere(const SolarInputs& inputs);

  /// Model with the calibrated inputs of a solar-activity level (SolarInputsOf).
  explicit KennewellAtmosphere(SolarActivity activity);

  const SolarInputs& inputs() const { return inputs_; }

  /// Exospheric temperature T of eq. (3) [K].
  double exospheric_temperature_k() const { return temperature_k_; }

  /// Scale height H(h) of eq. (5) [km] at altitude h_km [km]; T is double or a (nested)
  /// ceres::Jet.
  template <typename T>
  T ScaleHeightKm(const T& h_km) const {
    const T molecular_mass = 27.0 - 0.012 * (h_km - 200.0);
    // (T{} + T_exo) / m is a Jet / Jet division. Ceres' double / Jet overload (what
    // temperature_k_ / molecular_mass would call) rounds value and derivative differently in
    // the last bit, enough to move the leo-altitude solve (lgr, 6 nodes, 32 segments) from
    // 73 to 102 Ipopt iterations and its objective by 4e-7 relative.
    return (T{} + temperature_k_) / molecular_mass;
  }

  /// Density of eq. (6) [kg/m^3] at altitude h_km [km]. Smooth, no range check (the formula
  /// is evaluated as is outside 180-500 km); T is double or a (nested) ceres::Jet.
  template <typename T>
  T Density(const T& h_km) const {
    using std::exp;
    return 6e-10 * exp((175.0 - h_km) / ScaleHeightKm(h_km));
  }

  /// Density [kg/m^3]; throws std::out_of_range unless 180 <= h_km <= 500.
  double DensityChecked(double h_km) const;

 private:
  SolarInputs inputs_;
  double temperature_k_;
};

}  // namespace ocplab::problems::astro
