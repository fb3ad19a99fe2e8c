// Scene file -> SceneDef. Reads each section in a fixed order (ambient before
// emitters, whose temperature defaults to the ambient one), checks every
// value, then checks what spans sections (an emitter's composition exists,
// the spacing fits the domain).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "io/input_file.h"
#include "wisp/gas.h"
#include "scene/face_names.h"
#include "scene/json_parse.h"
#include "scene/json_reader.h"
#include "scene/load_air.h"
#include "scene/load_colliders.h"
#include "scene/load_pictures.h"
#include "scene/param_walk.h"
#include "sim/emitter_shapes.h"
#include "wisp/presets.h"
#include "wisp/scene_load.h"

namespace wisp {
namespace {

std::vector<std::string> shape_names(std::span<const params::ShapeKind> kinds) {
  std::vector<std::string> names;
  for (const auto& k : kinds) names.emplace_back(k.name);
  return names;
}

Vec3 unit_normal(ObjectReader& r, std::string_view key, Vec3 def) {
  const Vec3 n = r.vec3(key, def);
  const float l = length(n);
  if (l < 1e-6f) r.fail(key, "expected a non-zero direction [x, y, z]");
  // A direction that is already unit to float precision, as scene_to_json()
  // writes it, is kept: dividing it again moves it by an ulp, and the resolved
  // scene would not read back as itself.
  return std::abs(l - 1.0f) <= 1e-6f ? n : normalized(n);
}

// An emitter's shape (colliders have their own: load_colliders.cpp): its
// type, then the keys of its type's table.
ShapeDef read_emitter_shape(const Json& j, const std::string& ptr) {
  ObjectReader r(j, ptr);
  const std::vector<std::string> names = shape_names(params::emitter_shapes());
  if (!r.has("type")) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    r.fail("type", "missing; expected one of " + list);
  }
  const params::ShapeKind& kind = *params::find_shape(params::emitter_shapes(), r.string("type", "", names));
  ShapeDef s;
  s.type = kind.type;
  read_params(r, *kind.keys, &s, [&](const params::Param& p) {
    if (!is<&ShapeDef::normal>(p)) return false;
    s.normal = unit_normal(r, p.key, s.normal);
    return true;
  });
  r.finish();
  return s;
}

// One face: "wall", "outflow", or {"type": "inflow", "velocity": [...]}.
FaceDef read_face(const Json& j, const std::string& ptr) {
  if (j.is_string()) {
    const std::string word = j.get<std::string>();
    if (word == "inflow") {
      throw SceneError{ptr, "an inflow face needs its velocity: {\"type\": \"inflow\", \"velocity\": [vx, vy, vz]}"};
    }
    if (word != "wall" && word != "outflow") {
      throw SceneError{ptr, fmt::format("expected one of \"wall\", \"outflow\", got \"{}\" (an inflow face is "
                                        "{{\"type\": \"inflow\", \"velocity\": [vx, vy, vz]}})", excerpt(word))};
    }
    return {word == "wall" ? FaceType::wall : FaceType::outflow, {}};
  }
  if (!j.is_object()) {
    throw SceneError{ptr, fmt::format("expected \"wall\", \"outflow\" or {{\"type\": \"inflow\", \"velocity\": "
                                      "[vx, vy, vz]}}, got {}", json_kind(j))};
  }
  ObjectReader r(j, ptr);
  if (!r.has("type")) r.fail("type", "missing; an inflow face is {\"type\": \"inflow\", \"velocity\": [vx, vy, vz]}");
  r.string("type", "", {"inflow"});
  if (!r.has("velocity")) r.fail("velocity", "missing; an inflow face needs the velocity [vx, vy, vz] of its air (m/s)");
  FaceDef f{FaceType::inflow, r.vec3("velocity", {})};
  r.finish();
  return f;
}

// The faces the scene gives; the others follow `boundary`.
void read_faces(ObjectReader& r, DomainDef& d) {
  const Json* j = r.child("faces");
  if (!j) return;
  const std::string ptr = r.child_pointer("faces");
  if (!j->is_object()) {
    throw SceneError{ptr, fmt::format("expected an object of faces (x_min, x_max, y_min, y_max, z_min, z_max), got {}",
                                      json_kind(*j))};
  }
  ObjectReader faces(*j, ptr);
  for (int f = 0; f < kFaceCount; ++f) {
    if (const Json* face = faces.child(kFaceNames[f])) d.faces[f] = read_face(*face, faces.child_pointer(kFaceNames[f]));
  }
  faces.finish();
}

DomainDef read_domain(ObjectReader& root) {
  DomainDef d;
  const Json* j = root.child("domain");
  if (!j) return d;
  ObjectReader r(*j, root.child_pointer("domain"));
  read_params(r, params::domain_table(), &d, [&](const params::Param& p) {
    if (p.key == "faces") {
      read_faces(r, d);
      return true;
    }
    if (!is<&DomainDef::max>(p)) return false;
    read_param(r, p, &d);
    for (int a = 0; a < 3; ++a) {
      if (!(d.max[a] > d.min[a])) {
        r.fail(p.key, fmt::format("expected max > min on every axis; axis {} has min {:g}, max {:g}",
                                  "xyz"[a], d.min[a], d.max[a]));
      }
    }
    return true;
  });
  r.finish();
  return d;
}

AmbientDef read_ambient(ObjectReader& root) {
  AmbientDef a;
  const Json* j = root.child("ambient");
  if (!j) return a;
  ObjectReader r(*j, root.child_pointer("ambient"));
  read_params(r, params::ambient_table(), &a);
  r.finish();
  return a;
}

TimeStepDef read_time_step(const Json& j, const std::string& ptr) {
  TimeStepDef t;
  ObjectReader r(j, ptr);
  const params::Table& rows = params::time_step_table();
  const bool fixed = r.has("fixed");
  if (fixed && (r.has("max") || r.has("cfl"))) {
    r.fail(r.has("max") ? "max" : "cfl", "a time step is either {\"fixed\": s} or {\"max\": s, \"cfl\": c}, not both");
  }
  if (fixed) {
    t.adaptive = false;
    read_param(r, row<&TimeStepDef::fixed>(rows), &t);
  } else {
    read_param(r, row<&TimeStepDef::max>(rows), &t);
    read_param(r, row<&TimeStepDef::cfl>(rows), &t);
  }
  r.finish();
  return t;
}

SolverDef read_solver(ObjectReader& root, const AmbientDef& ambient) {
  SolverDef s;
  const Json* j = root.child("solver");
  if (!j) root.fail("solver", "missing; the solver section needs at least \"particle_spacing\" (m)");
  ObjectReader r(*j, root.child_pointer("solver"));
  // Left out, the rest density is the ambient air's.
  s.rest_density = static_cast<float>(ideal_gas_density(ambient.pressure, kMolarMassAir, ambient.temperature, 0.0));
  read_params(r, params::solver_table(), &s, [&](const params::Param& p) {
    if (p.has(params::kRequired) && !r.has(p.key)) {
      r.fail(p.key, "missing; expected the particle spacing in m, e.g. 0.02");
    }
    if (p.sub != &params::time_step_table()) return false;
    if (const Json* t = r.child(p.key)) s.time_step = read_time_step(*t, r.child_pointer(p.key));
    return true;
  });
  r.finish();
  return s;
}

std::vector<std::string> species_names() {
  std::vector<std::string> names;
  for (const GasSpecies& g : gas_species()) names.emplace_back(g.name);
  return names;
}

// "species": {"CO2": 0.5, "air": 0.5}, mass fractions summing to 1.
std::vector<SpeciesFraction> read_species(const Json& j, const std::string& ptr) {
  if (!j.is_object() || j.empty()) {
    throw SceneError{ptr, fmt::format("expected an object of species mass fractions, e.g. {{\"CO2\": 0.5, \"air\": 0.5}}, got {}",
                                      j.is_object() ? "an empty object" : json_kind(j))};
  }
  const std::vector<std::string> known = species_names();
  std::vector<SpeciesFraction> out;
  double total = 0;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = pointer_join(ptr, it.key());
    if (!find_gas_species(it.key())) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      const auto hint = closest_key(it.key(), known);
      throw SceneError{p, fmt::format("unknown species \"{}\"{}; expected one of {} (or give \"molar_mass\" instead of "
                                      "\"species\")", excerpt(it.key()), hint ? fmt::format(" (did you mean \"{}\"?)", *hint) : "",
                                      list)};
    }
    const float y = checked_float(it.value(), p, Range::between(0, 1));
    total += y;
    out.push_back({it.key(), y});
  }
  if (std::abs(total - 1.0) > 1e-3) {
    throw SceneError{ptr, fmt::format("the mass fractions add up to {:g}; expected 1", total)};
  }
  // Within 1e-3 of 1: normalised, so that mixing conserves what it should.
  // Fractions that already add to 1 at float precision (as scene_to_json()
  // writes them) are kept, so that a resolved scene reads back as itself.
  if (std::abs(total - 1.0) > 1e-6) {
    for (auto& f : out) f.mass_fraction = static_cast<float>(f.mass_fraction / total);
  }
  return out;
}

std::vector<CompositionDef> read_compositions(ObjectReader& root, const AmbientDef& ambient, const SolverDef& solver) {
  const Json* j = root.child("compositions");
  auto resolve = [&](CompositionDef c) {
    if (c.temperature <= 0) c.temperature = ambient.temperature;
    if (c.cooling_rate < 0) c.cooling_rate = solver.cooling_rate;
    return c;
  };
  if (!j) {
    std::vector<CompositionDef> out{resolve(find_composition_preset("smoke")->def)};
    if (ambient.air) out.push_back(ambient_air_composition(ambient, solver));
    return out;
  }
  const std::string ptr = root.child_pointer("compositions");
  if (!j->is_object() || j->empty()) {
    throw SceneError{ptr, fmt::format("expected an object of named compositions, e.g. {{\"smoke\": {{}}}}, got {}",
                                      j->is_object() ? "an empty object" : json_kind(*j))};
  }
  if (j->size() > 255) throw SceneError{ptr, fmt::format("at most 255 compositions, got {}", j->size())};
  std::vector<CompositionDef> out;
  for (auto it = j->begin(); it != j->end(); ++it) {
    ObjectReader r(it.value(), pointer_join(ptr, it.key()));
    CompositionDef c;
    read_params(r, params::composition_table(), &c, [&](const params::Param& p) {
      if (p.key == "preset") {
        if (r.has(p.key)) c = find_composition_preset(r.string(p.key, "", allowed_names(p)))->def;
        c.name = it.key();
        return true;
      }
      if (p.key == "species") {
        if (r.has("species") && r.has("molar_mass")) {
          r.fail("molar_mass", "give the gas either as \"species\" (mass fractions) or as \"molar_mass\", not both");
        }
        if (const Json* sp = r.child(p.key)) {
          c.species = read_species(*sp, r.child_pointer(p.key));
          c.molar_mass = 0;
        }
        return true;
      }
      if (p.key == "molar_mass") {
        if (r.has(p.key)) {
          read_param(r, p, &c);
          c.species = {{c.name + "_gas", 1.0f}};
        }
        return true;
      }
      // Defaults from other sections, unless the preset sets its own.
      if (is<&CompositionDef::temperature>(p) && c.temperature <= 0) {
        c.temperature = ambient.temperature;
      }
      if (is<&CompositionDef::cooling_rate>(p) && c.cooling_rate < 0) {
        c.cooling_rate = solver.cooling_rate;
      }
      return false;
    });
    r.finish();
    out.push_back(resolve(c));
  }
  const auto has_air = [&] {
    return std::any_of(out.begin(), out.end(), [](const CompositionDef& c) { return c.name == kAirComposition; });
  };
  if (ambient.air && !has_air()) {
    if (out.size() >= 255) throw SceneError{ptr, "at most 254 compositions in air mode, which adds \"air\""};
    out.push_back(ambient_air_composition(ambient, solver));
  }
  return out;
}

std::vector<EmitterDef> read_emitters(ObjectReader& root, const std::vector<CompositionDef>& comps) {
  std::vector<EmitterDef> out;
  const Json* j = root.child("emitters");
  if (!j) return out;
  const std::string ptr = root.child_pointer("emitters");
  if (!j->is_array()) throw SceneError{ptr, fmt::format("expected an array of emitters, got {}", json_kind(*j))};
  std::vector<std::string> names;
  names.reserve(comps.size());
  for (const auto& c : comps) names.push_back(c.name);
  for (std::size_t k = 0; k < j->size(); ++k) {
    ObjectReader r((*j)[k], fmt::format("{}/{}", ptr, k));
    EmitterDef e;
    read_params(r, params::emitter_table(), &e, [&](const params::Param& p) {
      const CompositionDef& c = comps[static_cast<std::size_t>(e.composition)];
      if (p.key == "composition") {
        const std::string comp = r.string(p.key, comps.front().name, names);
        e.composition = static_cast<int>(std::find(names.begin(), names.end(), comp) - names.begin());
        return true;
      }
      if (p.key == "shape") {
        if (const Json* s = r.child(p.key)) e.shape = read_emitter_shape(*s, r.child_pointer(p.key));
        return true;
      }
      if (p.key == "stop") {
        if (const Json* stop = r.child(p.key); stop && !stop->is_null()) {
          e.stop = checked_number(*stop, r.child_pointer(p.key), Range::at_least(e.start));
        }
        return true;
      }
      // Defaults from the composition and from the emitter's place in the list.
      if (is<&EmitterDef::temperature>(p)) e.temperature = c.temperature;
      if (is<&EmitterDef::lifetime>(p)) e.lifetime = c.lifetime;
      if (is<&EmitterDef::seed>(p)) e.seed = k + 1;
      return false;
    });
    r.finish();
    out.push_back(e);
  }
  return out;
}

OutputDef read_output(ObjectReader& root) {
  OutputDef o;
  const Json* j = root.child("output");
  if (!j) return o;
  ObjectReader r(*j, root.child_pointer("output"));
  const params::Table& rows = params::output_table();
  read_params(r, rows, &o, [&](const params::Param& p) {
    if (p.key == "preview_size") {
      if (const Json* sz = r.child(p.key)) std::tie(o.preview_width, o.preview_height) = read_pixel_size(*sz, r.child_pointer(p.key));
      return true;
    }
    // Read in the order of the messages that list the keys, checkpoint_every
    // first; scene.resolved.json writes preview_color first.
    const params::Param& checkpoint = row<&OutputDef::checkpoint_every>(rows);
    if (&p == &checkpoint) return true;
    if (is<&OutputDef::preview_color>(p)) {
      read_param(r, checkpoint, &o);
      read_param(r, p, &o);
      return true;
    }
    if (p.sub == &params::render_table()) {
      if (const Json* render = r.child(p.key)) o.render = read_render(*render, r.child_pointer(p.key));
      return true;
    }
    return false;
  });
  r.finish();
  return o;
}

std::string stem_of(std::string_view origin) {
  const std::string stem = std::filesystem::path(std::string(origin)).stem().string();
  return stem.empty() || origin == "<string>" ? "scene" : stem;
}

SceneDef read_scene(const Json& j, std::string_view origin) {
  ObjectReader root(j, "");
  SceneDef s;
  s.name = root.string("name", stem_of(origin));
  if (s.name.empty()) root.fail("name", "expected a non-empty name");
  s.domain = read_domain(root);
  s.ambient = read_ambient(root);
  s.solver = read_solver(root, s.ambient);
  s.compositions = read_compositions(root, s.ambient, s.solver);
  s.emitters = read_emitters(root, s.compositions);
  s.colliders = read_colliders(root, s.solver, s.ambient, origin);
  s.output = read_output(root);
  root.finish();
  resolve_air_mode(j, s);

  // Across sections.
  const Vec3 extent = s.domain.max - s.domain.min;
  const float smallest = std::min({extent.x, extent.y, extent.z});
  if (s.solver.particle_spacing * 2 > smallest) {
    throw SceneError{"/solver/particle_spacing",
                     fmt::format("{:g} m is too coarse for a domain whose smallest side is {:g} m; "
                                 "expected at most half of it", s.solver.particle_spacing, smallest)};
  }
  for (std::size_t k = 0; k < s.emitters.size(); ++k) {
    const EmitterDef& e = s.emitters[k];
    if (e.mode != EmitMode::burst) continue;
    // Particle ids are 32-bit; a burst that large would not fit in memory anyway.
    const double n = lattice_count(e.shape, s.solver.particle_spacing);
    if (n > 2147483647.0) {
      throw SceneError{fmt::format("/emitters/{}/shape", k),
                       fmt::format("a burst of {:.3g} particles is more than a scene may hold (2^31); make the shape "
                                   "smaller or solver.particle_spacing larger", n)};
    }
  }
  if (s.solver.time_step.adaptive == false && s.solver.time_step.fixed > 1.0 / s.output.fps) {
    throw SceneError{"/solver/time_step/fixed",
                     fmt::format("{:g} s is longer than one output frame (1/fps = {:g} s)",
                                 s.solver.time_step.fixed, 1.0 / s.output.fps)};
  }
  return s;
}

// "line:col" of a byte offset.
std::string line_col(std::string_view text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  return fmt::format("{}:{}", line, col);
}


constexpr std::size_t kMaxSceneBytes = 16u << 20;

}  // namespace

Expected<SceneDef> parse_scene(std::string_view text, std::string_view origin) {
  auto located = [origin](const SceneError& e) {
    return Error{Error::Kind::invalid_input, fmt::format("{}: {}", origin, e.pointer.empty() ? "/" : e.pointer),
                 e.message};
  };
  if (text.size() > kMaxSceneBytes) {
    return Error{Error::Kind::invalid_input, std::string(origin),
                 fmt::format("is {:.1f} MB; a scene file is at most {} MB", static_cast<double>(text.size()) / 1048576.0,
                             kMaxSceneBytes >> 20)};
  }
  Json j;
  std::string at_value;
  try {
    j = parse_scene_json(text, at_value);
  } catch (const Json::out_of_range& e) {
    // "number overflow parsing '1e400'": keep the number as written.
    const std::string what = e.what();
    const auto a = what.find('\''), b = what.rfind('\'');
    const std::string number = a != std::string::npos && b > a ? what.substr(a + 1, b - a - 1) : "a number";
    return Error{Error::Kind::invalid_input, fmt::format("{}: {}", origin, at_value),
                 fmt::format("expected a finite number, got {}, which is too large for a double", number)};
  } catch (const Json::parse_error& e) {
    // e.byte is one past the offending character.
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    // Keep the parser's reason, drop its own position prefix.
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    return Error{Error::Kind::invalid_input, fmt::format("{}:{}", origin, line_col(text, at)),
                 "invalid JSON: " + what};
  } catch (const SceneError& e) {
    return located(e);  // a duplicate key, or a limit passed
  }
  try {
    return read_scene(j, origin);
  } catch (const SceneError& e) {
    return located(e);
  }
}

Expected<SceneDef> load_scene_file(const std::string& path) {
  auto text = read_input_file(path, "scene file", "a scene file (.json)", kMaxSceneBytes);
  if (!text) return text.error();
  return parse_scene(*text, path);
}

std::string slug(std::string_view name) {
  std::string out;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) out += static_cast<char>(std::tolower(u));
    else if (c == '-' || c == '_') out += c;
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "scene" : out;
}

}  // namespace wisp
