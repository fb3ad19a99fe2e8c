#pragma once
// Validation experiments: scenes from scenes/validation/ run through the
// public API and measured against theory (physics.md section 4). The
// validation program (apps/validation) writes their series for the plots in
// docs/validation.md; the tests run shorter versions and hold them to bands.

#include <string>
#include <vector>

#include "wisp/scene.h"

namespace wisp::validation {

// A table for a plot: named columns, one row per sample.
struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::string csv() const;
};

// The settling speed (m/s) theory gives a droplet of `diameter` (m) and
// material density (kg/m^3) in air at 293.15 K and 101325 Pa, written out
// from physics.md apart from the engine's: Stokes with the Cunningham
// correction while Re <= 1, Schiller-Naumann beyond.
double settling_theory(double diameter, double particle_density);

// The centroid fall speed (m/s) over `seconds` of a lattice cloud carrying
// aerosol of `diameter` (m) and material density (kg/m^3), with the cloud's
// own buoyancy off so that only the aerosol's slip moves it.
double cloud_fall_speed(double diameter, double particle_density, double seconds);

// The vertical acceleration (m/s^2) over 0.1 s of one particle of a preset
// at `temperature` (K), alone in still air, with cooling, entrainment,
// evaporation, drag and turbulence off.
double parcel_acceleration(const std::string& preset, double temperature);

// The density (kg/m^3) at emission of one particle of a preset at
// `temperature` (K): its mass over the spacing cubed, with rest_density the
// ambient air's (293.15 K, 101325 Pa).
double parcel_density(const std::string& preset, double temperature);

// Two compositions stirred together in a closed box: the relative drift of
// the total mass of every species and aerosol (every Y_ and aerosol_
// attribute), and how far they have mixed.
struct Mixing {
  double largest_drift = 0;  // over every fraction and every sample
  Series history;            // time, then the drift of each fraction, then the mixed share
};
Mixing mixing(const SceneDef& scene, double seconds);

// Heavy fog released from a lock on a floor (Benjamin 1968; Huppert & Simpson 1980).
struct GravityCurrent {
  double reduced_gravity = 0;  // m/s^2, g' = g (rho_p - rho_a) / rho_a
  double lock_height = 0;      // m
  double depth = 0;            // m, mean depth of the current behind its head while it runs
                               // (while at least three particle layers deep)
  double speed = 0;            // m/s, of the front, fitted while it runs
  double intercept = 0;        // m, the fitted front position at t = 0
  double froude = 0;           // speed / sqrt(g' depth)
  double froude_lock = 0;      // speed / sqrt(g' lock_height)
  Series front;                // time, front position, depth
};
GravityCurrent gravity_current(const SceneDef& scene, double seconds);

// A continuous hot source (Morton, Taylor & Turner 1956).
struct Plume {
  // Fitted from 0.2 to 0.8 m above the source, where the plume is established
  // and rises steadily.
  double spreading_rate = 0;   // db/dz of the top-hat radius b = sqrt(2 <r^2>)
  double origin = 0;           // m, the height where the fitted b is zero (virtual origin)
  double alpha = 0;            // entrainment coefficient, 5/6 db/dz
  double upper_spreading_rate = 0;  // db/dz fitted from 0.8 m to the top of the domain
  Series profile;              // height, top-hat radius, particles sampled
};
// Averages over [average_from, seconds].
Plume plume(const SceneDef& scene, double seconds, double average_from);

// A single hot burst rising as a thermal.
struct Thermal {
  double radius_over_height = 0;  // dr/dz of the cloud's radius against its height
  double height_exponent = 0;     // n in z - z0 ~ t^n, fitted (1/2 for a thermal of fixed buoyancy)
  Series path;                    // time, height, radius
};
Thermal thermal(const SceneDef& scene, double seconds);

// Heavy fog under warm smoke at rest: how far particles cross the interface.
struct TwoLayer {
  double interface = 0;         // m, height of the interface
  double largest_crossing = 0;  // m, furthest any particle got past the interface from its own side
  double largest_move = 0;      // m, largest displacement of any particle
  Series history;               // time, largest crossing, largest displacement
};
TwoLayer two_layer(const SceneDef& scene, double seconds);

}  // namespace wisp::validation
