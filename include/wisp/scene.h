#pragma once
// Scene definition: plain structs with physical defaults in SI units
// (m, s, kg, K, Pa). A SceneDef is produced by load_scene() (scene_load.h),
// which validates every value once; the engine trusts it afterwards.
// docs/scene-format.md documents each key; the defaults live here only.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "wisp/quat.h"
#include "wisp/vec3.h"

namespace wisp {

enum class Boundary { open, closed };
enum class NeighbourMode { exact, cell_average };
enum class PressureSolver { wcsph, dfsph };
enum class EmitMode { continuous, burst };
// Emitters use point, sphere, disc and box; colliders every type but point
// and disc. The last four combine the shapes in `children`.
enum class ShapeType {
  point, sphere, disc, box, plane, cylinder, capsule, cone, torus, mesh,
  csg_union, csg_intersection, csg_difference, shell
};
enum class ColliderRole { obstacle, container };
enum class Interpolation { linear, smooth };
enum class PreviewColor { temperature, composition };

// What one face of the domain's box does. A wall keeps particles in; an
// outflow lets them leave (at the ambient pressure); an inflow lets air in at
// its velocity (ambient.air only). In air mode an open face has a buffer layer
// of particles beyond it (sim/open_faces.cpp).
// `follow`: as domain.boundary says (a scene made in code need not set faces).
enum class FaceType { follow, wall, outflow, inflow };
struct FaceDef {
  FaceType type = FaceType::follow;
  Vec3 velocity{0, 0, 0};       // m/s, of the air an inflow face lets in
};
// The faces in the order x_min, x_max, y_min, y_max, z_min, z_max: face f
// is on axis f / 2, at the axis' max when f is odd.
constexpr int kFaceCount = 6;
constexpr int face_axis(int f) { return f / 2; }
constexpr bool face_is_max(int f) { return (f & 1) != 0; }

// Where particles are simulated. Outside an "open" domain particles are removed;
// a "closed" domain is a box of walls. `faces` sets each face on its own;
// faces a scene does not give follow `boundary` (resolved at load).
struct DomainDef {
  Vec3 min{-1, 0, -1};          // m
  Vec3 max{1, 3, 1};            // m
  Boundary boundary = Boundary::open;
  std::array<FaceDef, kFaceCount> faces{};
  float friction = 0.0f;        // Coulomb coefficient of the closed walls, 0 = slip
  float restitution = 0.0f;     // normal velocity kept after a wall hit, 0..1

  FaceType face_type(int f) const {
    const FaceType t = faces[static_cast<std::size_t>(f)].type;
    if (t != FaceType::follow) return t;
    return boundary == Boundary::closed ? FaceType::wall : FaceType::outflow;
  }
  bool is_wall(int f) const { return face_type(f) == FaceType::wall; }
  bool any_wall() const {
    for (int f = 0; f < kFaceCount; ++f) {
      if (is_wall(f)) return true;
    }
    return false;
  }
  // Where the wall of face f is, +-inf where the face is open: along its
  // axis, the walls on the low and high side.
  float wall_lo(int axis) const { return is_wall(2 * axis) ? min[axis] : -std::numeric_limits<float>::infinity(); }
  float wall_hi(int axis) const { return is_wall(2 * axis + 1) ? max[axis] : std::numeric_limits<float>::infinity(); }
};

// The still air the smoke lives in.
struct AmbientDef {
  float temperature = 293.15f;  // K
  float pressure = 101325.0f;   // Pa, sets the ideal-gas densities of air and smoke
  Vec3 gravity{0, -9.81f, 0};   // m/s^2
  Vec3 wind{0, 0, 0};           // m/s, the velocity drag relaxes toward
  // Air mode: the domain's free volume is filled with particles of the
  // composition "air" too, and the smoke moves through them (sim/air.cpp):
  // buoyancy, added mass and the air's resistance come from the pressure
  // field instead of the buoyancy, drag and entrainment models.
  bool air = false;
  // m: air mode simulates only the air within this distance of the smoke
  // (sim/air_band.h); 0 fills the whole domain.
  float air_band = 0.0f;
};

// The composition air mode fills the domain with (a scene may define its own
// "air"; otherwise one is added at load).
inline constexpr const char* kAirComposition = "air";

// Curl-noise turbulence (Bridson et al. 2007): divergence-free stirring.
struct TurbulenceDef {
  float amplitude = 0.5f;       // m/s^2
  float scale = 0.2f;           // m, length scale of the noise
  float frequency = 1.0f;       // 1/s, how fast the noise field evolves
  uint32_t seed = 1;
};

// The divergence-free solver (Bender & Koschier 2015): pressure from two
// iterative solves per step instead of an equation of state, so the time
// step follows the flow speed, not a sound speed.
struct DfsphDef {
  float max_density_error = 0.001f;     // mean compression the density solve leaves, fraction of rest density
  float max_divergence_error = 0.001f;  // mean compression rate the divergence solve leaves, fraction per step
  int max_iterations = 100;             // per solve
};

struct TimeStepDef {
  bool adaptive = true;
  float fixed = 0.002f;         // s, when !adaptive; a scene that asks for a fixed step gives it
                                // (rounded down to divide the frame interval evenly)
  float max = 0.004f;           // s, upper bound when adaptive
  float cfl = 0.4f;             // Courant number on h / (sound speed + |v|max)
};

struct SolverDef {
  float particle_spacing = 0;   // m, required: lattice spacing of emitted particles
  float smoothing_ratio = 1.5f; // h = ratio * spacing (kernel support 2h)
  float rest_density = 1.2041098f;  // kg/m^3, the SPH density of ambient air; a particle's mass is
                                // rest_density * spacing^3 * (its gas density / the air's) at emission.
                                // A scene without the key takes its ambient air's p M / (R T)
                                // (1.204 at 293.15 K and 101325 Pa), so masses are physical
  float stiffness = 20.0f;      // m^2/s^2, p = stiffness (rho - rho0); sound speed sqrt(stiffness)
  bool clamp_pressure = true;   // p >= 0, so that sparse smoke is not pulled together
  float viscosity = 0.01f;      // m^2/s, kinematic (effective at particle resolution)
  float thermal_diffusivity = 0.001f;  // m^2/s, effective (eddy) value; compositions add theirs
  float cooling_rate = 0.3f;    // 1/s, relaxation of T toward ambient; compositions may set their own
  float mixing_diffusivity = 0.001f;   // m^2/s, effective diffusivity of species and aerosol between particles
  float drag = 0.5f;            // 1/s, relaxation of v toward the wind
  float vorticity_confinement = 0.2f;  // 1/s, epsilon in a = epsilon h (N x omega)
  float damping = 0.0f;         // dimensionless, a = -damping |omega| (v - wind)
  float buoyancy_scale = 1.0f;  // multiplier on the ideal-gas buoyancy, for art direction
  float max_speed = 100.0f;     // m/s, a particle faster than this means the run diverged
  uint32_t max_particles = 10000000;  // at most this many alive: emission and splitting stop there
  TurbulenceDef turbulence;
  NeighbourMode neighbours = NeighbourMode::exact;
  PressureSolver pressure_solver = PressureSolver::wcsph;  // wcsph: p from stiffness; dfsph: iterative
  DfsphDef dfsph;
  TimeStepDef time_step;

  float h() const { return smoothing_ratio * particle_spacing; }
  float support() const { return 2.0f * h(); }
  float particle_mass() const {
    return rest_density * particle_spacing * particle_spacing * particle_spacing;
  }
};

// One gas species of a composition's carrier gas, by mass fraction.
struct SpeciesFraction {
  std::string species;          // a name from gas_species() (wisp/gas.h), or "<composition>_gas"
  float mass_fraction = 1.0f;
};

// What a composition's gas carries: droplets, soot or ash, all of one size.
struct AerosolDef {
  float loading = 0.0f;         // kg aerosol per kg gas
  float diameter = 1e-6f;       // m
  float density = 1000.0f;      // kg/m^3, of the particle material
  float evaporation_rate = 0.0f;  // 1/s, the aerosol turns into gas at this rate
  std::string evaporates_to = "H2O";  // the species the evaporated mass becomes
};

// What a smoke is made of, in physical units (physics.md sections 2-3); the
// presets (presets.h) say where each value comes from.
struct CompositionDef {
  std::string name;
  std::vector<SpeciesFraction> species{{"air", 1.0f}};  // the carrier gas, fractions summing to 1
  float molar_mass = 0;         // kg/mol of a gas given by its molar mass alone (one species
                                // "<name>_gas"); 0 = the species' mixture
  float temperature = 0;        // K, at the source; 0 = the ambient temperature (resolved at load)
  float cooling_rate = -1;      // 1/s, toward ambient; < 0 = solver.cooling_rate (resolved at load)
  float thermal_diffusivity = 2.2e-5f;  // m^2/s, molecular, added to the solver's effective value
  float entrainment = 0.0f;     // entrainment coefficient alpha: ambient air joins the smoke's edge
                                // at alpha times its speed through the air (Morton, Taylor & Turner 1956)
  AerosolDef aerosol;
  Vec3 color{0.8f, 0.8f, 0.8f};  // linear RGB, 0..1
  float albedo = 0.9f;          // single-scattering albedo, 0..1
  float extinction = 4400.0f;   // m^2/kg, mass extinction coefficient of the aerosol
  float lifetime = 10.0f;       // s, of a particle; an emitter may set its own
  float fade_in = 0.0f;         // s, the visible amount rises from 0 over this age
  float fade_out = 0.0f;        // s, and falls to 0 over this time before the lifetime ends
};

// An emitter or collider shape. Which fields matter depends on the type:
// point: center; sphere: center, radius; disc: center, radius, normal;
// box: center, size; plane: center (a point on it), normal (pointing into the fluid).
// Collider shapes also have, in their own frame (axis y, centred on `center`):
// cylinder: radius, height, capped (false: an open tube whose wall is
// `thickness` thick inside the radius); capsule: radius, height (between the
// centres of its end caps); cone: radius (base, at -height/2), top_radius
// (0 = a point), height; torus: radius (of the ring), tube_radius (in the xz
// plane); mesh: file, voxel, thickness (of an open mesh's shell).
// csg_union / csg_intersection: of children; csg_difference: the first child
// less the others; shell: a wall `thickness` thick inside the surface of its
// one child, without the side `open` ("+y", "-x", ...; "" = closed).
// Every collider shape is rotated by `rotation` and scaled by `scale` about
// `center`, then placed there; children are placed in their parent's frame.
struct ShapeDef {
  ShapeType type = ShapeType::point;
  Vec3 center{0, 0, 0};         // m
  float radius = 0.1f;          // m
  Vec3 normal{0, 1, 0};         // unit
  Vec3 size{0.1f, 0.1f, 0.1f};  // m, full edge lengths
  Quat rotation;                // of the shape about its center
  float scale = 1.0f;           // uniform, about its center
  float height = 0.2f;          // m: cylinder, capsule, cone
  float top_radius = 0.0f;      // m: cone
  float tube_radius = 0.02f;    // m: torus
  bool capped = true;           // cylinder
  float thickness = 0.0f;       // m: shell, open cylinder, open mesh; 0 = one particle spacing (resolved at load)
  std::string open;             // shell: the open side, "" or one of +x -x +y -y +z -z
  std::string file;             // mesh: .obj or .stl; the scene names it relative to its folder, the
                                // loader stores it absolute
  float voxel = 0.0f;           // m: mesh distance-field cell; 0 = half the particle spacing (resolved at load)
  std::vector<ShapeDef> children;  // csg and shell
};

// A surface's physical behaviour (wisp presets lists the built-in ones).
struct MaterialDef {
  std::string name;             // the preset it started from (informative; keys beside it override it)
  float friction = 0.3f;        // Coulomb coefficient on impact, 0 = slip
  float roughness = 0.0f;       // wall skin friction in the contact layer: 0 = slip, 1 = the
                                // tangential speed halves while the smoke moves one spacing
  float restitution = 0.0f;     // 0..1, of the normal speed on impact
  float temperature = 0.0f;     // K, of the wall; 0 = the ambient temperature (resolved at load)
  float heat_transfer = 0.0f;   // W/(m^2 K), convective coefficient; 0 = insulated
  float deposition = 0.0f;      // 0..1, the fraction of the aerosol reaching the wall that sticks
  float porosity = 0.0f;        // 0..1, the fraction of particles that pass through
  float pressure_loss = 0.0f;   // 0..1, the fraction of its speed a particle loses passing through
  float filtering = 0.0f;       // 0..1, the fraction of its aerosol a passing particle leaves behind
};

struct Keyframe {
  double time = 0;              // s
  Vec3 position{0, 0, 0};       // m, offset from the rest pose
  Quat rotation;                // about the pivot, from the rest pose
};

// Kinematic motion: constant velocities, or keyframes (which then replace
// them). The collider turns about `pivot` (world, at rest), which defaults to
// the shape's center.
struct MotionDef {
  Vec3 velocity{0, 0, 0};           // m/s
  Vec3 angular_velocity{0, 0, 0};   // rad/s, about the pivot
  Vec3 pivot{0, 0, 0};
  bool pivot_set = false;           // false: the shape's center (resolved at load)
  std::vector<Keyframe> keyframes;  // sorted by time; held before the first and after the last
  Interpolation interpolation = Interpolation::linear;
  bool moves() const {
    return !keyframes.empty() || velocity != Vec3{} || angular_velocity != Vec3{};
  }
};

struct EmitterDef {
  int composition = 0;          // index into SceneDef::compositions
  EmitMode mode = EmitMode::continuous;
  ShapeDef shape;
  float rate = 1000.0f;         // particles/s (continuous)
  Vec3 velocity{0, 0, 0};       // m/s
  float velocity_jitter = 0.0f; // m/s, radius of a uniform random ball added to velocity
  float position_jitter = 0.0f; // fraction of the spacing, radius of a random ball
  float temperature = 293.15f;  // K; a scene that omits it gets the composition's temperature
  float lifetime = 10.0f;       // s; a scene that omits it gets the composition's lifetime
  double start = 0.0;           // s
  double stop = std::numeric_limits<double>::infinity();  // s (continuous)
  uint64_t seed = 1;            // a scene that omits it gets 1 + the emitter's index
};

struct ColliderDef {
  ShapeDef shape;               // any collider shape
  ColliderRole role = ColliderRole::obstacle;  // obstacle: the fluid is outside; container: inside
  MaterialDef material;
  MotionDef motion;
};

// A camera looking from `position` at `target`; unset, it frames the domain
// as the previews do.
struct CameraDef {
  bool set = false;             // false: framed on the domain (resolved at render time)
  Vec3 position{0, 0, 0};       // m
  Vec3 target{0, 0, 0};         // m
  float fov = 40.0f;            // degrees, vertical field of view
};

enum class LightType { directional, point };
enum class VtkKind { polydata, unstructured };  // .vtp, .vtu

// The offline volume renderer (wisp render, and output.render in scenes).
struct RenderDef {
  bool enabled = false;         // render frames during `wisp run` (into render/)
  int every = 1;                // every Nth frame (and the last)
  int width = 640;              // px
  int height = 480;             // px
  CameraDef camera;
  LightType light = LightType::directional;
  Vec3 light_direction{-0.5f, -1.0f, -0.35f};  // toward which the light shines (directional)
  Vec3 light_position{0, 3, 0}; // m (point); its intensity falls off as 1/r^2 from 1 m
  Vec3 light_color{1.0f, 0.96f, 0.9f};         // linear RGB
  float light_intensity = 3.0f; // radiance scale of the light
  Vec3 sky_color{0.55f, 0.65f, 0.8f};          // linear RGB, the ambient light from every side
  float sky_intensity = 0.35f;
  Vec3 background{0.62f, 0.68f, 0.76f};        // linear RGB, behind everything
  bool ground = true;           // a plane at the domain's floor (min y)
  Vec3 ground_color{0.42f, 0.4f, 0.37f};       // linear RGB albedo
  float voxel = 0.0f;           // m, of the density grid; 0 = half the particle spacing
  float step = 0.5f;            // ray-march step, in voxels
  bool shadows = true;          // shadow rays through the smoke (self-shadowing)
  std::string video;            // "", "mp4" or "gif": also a video of the frames (needs ffmpeg)
};

// Volumes and particle files beside the PLY frames (output.export in scenes,
// and wisp export).
struct ExportDef {
  bool vdb = false;             // vdb/frame_NNNNN.vdb: float grids density, temperature, vec3 velocity
  bool vtk = false;             // vtk/frame_NNNNN.vtp (or .vtu) and vtk/frames.pvd
  VtkKind vtk_kind = VtkKind::polydata;
  int every = 1;                // every Nth frame (and the last)
  float voxel = 0.0f;           // m, of the VDB grids; 0 = half the particle spacing
};

struct OutputDef {
  float fps = 30.0f;            // frames per simulated second
  int frames = 150;             // frames after frame 0
  int preview_every = 10;       // a PNG every N frames (and the last); 0 = none
  int preview_width = 640;      // px
  int preview_height = 480;     // px
  PreviewColor preview_color = PreviewColor::temperature;  // what colours the particles in previews
  int checkpoint_every = 0;     // a checkpoint every N frames (and at frame 0); 0 = none
  RenderDef render;
  ExportDef exports;            // the scene's "export" key
};

struct SceneDef {
  std::string name = "scene";   // a scene file that omits it is named after the file
  DomainDef domain;
  AmbientDef ambient;
  SolverDef solver;
  std::vector<CompositionDef> compositions;
  std::vector<EmitterDef> emitters;
  std::vector<ColliderDef> colliders;
  OutputDef output;

  // The index of the composition air mode fills the domain with, or -1
  // outside air mode.
  int air_composition() const {
    if (!ambient.air) return -1;
    for (std::size_t k = 0; k < compositions.size(); ++k) {
      if (compositions[k].name == kAirComposition) return static_cast<int>(k);
    }
    return -1;
  }
};

}  // namespace wisp
