#!/usr/bin/env python3
"""One LEO altitude-maintenance cycle (Park et al. 2008, problem leo-altitude) solved from
Python and plotted: altitude, thrust and mass over the cycle (leo_cycle.png), then a sweep of
the reference altitude with the fuel per day against altitude (leo_sweep.png).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/leo_cycle.py --out leo-plots

The states are canonical (problems/leo/leo_altitude.h): r in Earth radii, m in units of the
initial mass, T in force units m0 DU/TU^2 with DU = R_E = 6378.137 km and TU = sqrt(DU^3/mu),
mu = 398600.4418 km^3/s^2 (problems/astro/constants.h).
"""

import argparse
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

import ocplab  # noqa: E402

EARTH_RADIUS_KM = 6378.137
MU_KM3_S2 = 398600.4418
TIME_UNIT_S = math.sqrt(EARTH_RADIUS_KM ** 3 / MU_KM3_S2)


def force_unit_mN(mass_kg):
    """m0 DU / TU^2 in mN."""
    return mass_kg * EARTH_RADIUS_KM * 1e3 / TIME_UNIT_S ** 2 * 1e3


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="directory of the PNGs")
    parser.add_argument("--period-days", type=float, default=1.03, help="cycle length tau")
    parser.add_argument("--points", type=int, default=6, help="LGR points per interval")
    parser.add_argument("--intervals", type=int, default=32, help="LGR intervals")
    parser.add_argument("--altitudes", default="400,425,450,475,500",
                        help="reference altitudes of the sweep, km")
    arguments = parser.parse_args()
    os.makedirs(arguments.out, exist_ok=True)
    mesh = ocplab.SolveOptions(transcription="lgr", intervals=arguments.intervals,
                               points_per_interval=arguments.points)
    params = {"period_days": arguments.period_days}

    result = ocplab.solve("leo-altitude", params=params, options=mesh)
    print(result, "fuel per day %.6g kg" % result.derived["fuel_per_day_kg"])
    mass_kg = result.parameters["mass_kg"]
    t = numpy.linspace(result.t[0], result.t[-1], 2000)
    x, _ = result.interpolate(t)
    hours = t * TIME_UNIT_S / 3600.0
    figure, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 8))
    axes[0].plot(hours, (x[:, 0] - 1.0) * EARTH_RADIUS_KM)
    axes[0].set_ylabel("altitude [km]")
    # The thrust at the nodes: the polynomial through them overshoots its bounds [0, T_max]
    # between nodes where the control switches.
    axes[1].plot(result.t * TIME_UNIT_S / 3600.0, result.u[:, 0] * force_unit_mN(mass_kg), ".-")
    axes[1].set_ylabel("thrust [mN]")
    axes[2].plot(hours, x[:, 3] * mass_kg)
    axes[2].set_ylabel("mass [kg]")
    axes[2].set_xlabel("time [h]")
    axes[0].set_title("leo-altitude, %s: %s" % (result.transcription, result.verdict.reason
                                                if not result.verdict.verified else "verified"))
    figure.tight_layout()
    figure.savefig(os.path.join(arguments.out, "leo_cycle.png"), dpi=100)

    altitudes = arguments.altitudes.split(",")  # as text, read like `--set altitude_km=...`
    rows = ocplab.sweep("leo-altitude", grid={"altitude_km": altitudes}, params=params,
                        options=mesh)
    solved = [row for row in rows if row["verdict"]["verified"]]
    for row in rows:
        print("altitude %s km: %s, fuel per day %s kg" % (
            row["case"]["altitude_km"], row["status"], row["derived"].get("fuel_per_day_kg")))
    figure, axis = plt.subplots(figsize=(8, 5))
    axis.plot([row["parameters"]["altitude_km"] for row in solved],
              [row["derived"]["fuel_per_day_kg"] for row in solved], "o-", label="cycle")
    axis.plot([row["parameters"]["altitude_km"] for row in solved],
              [row["derived"]["fuel_t_equals_drag_per_day_kg"] for row in solved], "s--",
              label="T = drag")
    axis.set_xlabel("reference altitude [km]")
    axis.set_ylabel("fuel [kg/day]")
    axis.set_yscale("log")
    axis.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(arguments.out, "leo_sweep.png"), dpi=100)
    return 0 if len(solved) == len(rows) and result.verdict.verified else 1


if __name__ == "__main__":
    raise SystemExit(main())
