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
// correction and the Schiller-Naumann drag at every Reynolds number.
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

// Heavy fog released from a lock on a floor (Benjamin 1968; Huppert & Simpson 1980);
// in air mode, under the air it displaces (Shin, Dalziel & Linden 2004).
struct GravityCurrent {
  double reduced_gravity = 0;  // m/s^2, g' = g (1 - rho_a / rho_p), as the model applies it
  double lock_height = 0;      // m
  double depth = 0;            // m, mean depth of the current behind its head while it runs
                               // (while at least three particle layers deep)
  double speed = 0;            // m/s, of the front, fitted while it runs
  double intercept = 0;        // m, the fitted front position at t = 0
  double froude = 0;           // speed / sqrt(g' depth)
  double froude_lock = 0;      // speed / sqrt(g' lock_height)
  // Air mode: the air's mean horizontal velocity above half the channel's
  // height and behind the front, over the fit's window (negative: back
  // toward the lock, the return flow over the current). 0 in smoke-only mode.
  double return_flow = 0;      // m/s
  Series front;                // time, front position, depth
};
GravityCurrent gravity_current(const SceneDef& scene, double seconds);

// A continuous hot source (Morton, Taylor & Turner 1956).
struct Plume {
  // Fitted over the far field, chosen before any run: from five source radii
  // above the source to 0.4 m below the top of the domain (air mode: from
  // five source diameters to 80 % of the domain's height). In air mode only
  // the released fluid counts, not the air.
  double spreading_rate = 0;     // db/dz of the top-hat radius b = sqrt(2 <r^2>)
  double origin = 0;             // m, the height where the fitted b is zero (virtual origin)
  double alpha = 0;              // entrainment coefficient, 5/6 db/dz
  double velocity_exponent = 0;  // m in w_c ~ (z - origin)^m, w_c the mean within half the radius of the axis
  Series profile;                // height, top-hat radius, particles sampled, centreline velocity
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

// Air mode: still air in a closed box, from the fill at rest: how fast any
// particle moves, how far the density is from the lattice's rest, and how far
// the layers next to the walls (floor, ceiling, sides) are from it on average.
struct StillAir {
  double largest_speed = 0;        // m/s, at the end
  double mean_density_error = 0;   // mean |rho / rho_rest - 1| at the end
  double worst_wall_layer = 0;     // largest |mean rho / rho_rest - 1| of the six wall layers at the end
  Series history;                  // time, largest speed, median speed
};
StillAir still_air(const SceneDef& scene, double seconds);

// A 0.4 m cube of particles set turning rigidly at omega (rad/s) about z,
// v = omega x x, whose curl is 2 omega: how far the SPH vorticity of its
// interior particles (a support and more from the surface) is from that.
struct RigidRotation {
  int interior = 0;            // particles measured
  double largest_error = 0;    // max |omega_z - 2 omega| / (2 omega)
  double largest_cross = 0;    // max |(omega_x, omega_y)| / (2 omega)
};
RigidRotation rigid_rotation(double omega);

// Two slabs of one gas at rest in a closed box, x < 0 of thermal diffusivity
// a1 at 303.15 K, x > 0 of a2 at 293.15 K, after `seconds`, against two
// semi-infinite media in contact (Carslaw & Jaeger 1959, section 2.15): the
// interface at T_s = (e1 T1 + e2 T2) / (e1 + e2), e = sqrt(a) at equal
// rho c_p, and T = T_s + (T_k - T_s) erf(|x| / (2 sqrt(a_k t))) on each side.
struct CompositeSlabs {
  double interface_temperature = 0;  // K, the theory's T_s
  double largest_error = 0;          // max |T - theory| / (T1 - T2), over the one-dimensional interior
  Series profile;                    // x, T, theory along the box's axis
};
CompositeSlabs composite_slabs(double a1, double a2, double seconds);

// Lone drops of `diameter` (m) and material density (kg/m^3) in still air
// at `temperature` (K) and `pressure` (Pa), their gas's buoyancy off, one at
// each height (m) above a domain whose corner is `offset` m from the origin
// on every axis: the speed (m/s) each falls at, over the time it takes to
// fall about `fall` metres.
std::vector<double> lone_drop_speeds(double diameter, double particle_density, double temperature,
                                     double pressure, const std::vector<double>& heights, double offset,
                                     double fall);

// A lone particle of air at 400 K resting over a 250 K wall of heat transfer
// coefficient 5 W/(m^2 K), after `seconds`: T - T_w over what Newton
// cooling of the gas it stands for leaves (1 when they agree).
double wall_cooling(double seconds);

}  // namespace wisp::validation
