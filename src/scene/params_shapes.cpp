// The shapes: one table per shape type, its keys (after "type") in the order
// the loader reads them and scene.resolved.json writes them. The rows marked
// custom, and the checks beside them (unit normals, a torus's tube, an open
// cylinder's thickness, a mesh's path), are read in load.cpp and
// load_colliders.cpp.
#include <array>

#include "wisp/params.h"
#include "wisp/scene.h"

namespace wisp::params {
namespace {

using S = ShapeDef;

constexpr std::string_view kOpenSides[] = {"", "+x", "-x", "+y", "-y", "+z", "-z"};

// Emitter shapes: not rotated.
constexpr Param kEmitterCenter = param<&S::center>("center", "m", "the middle of the shape");
constexpr Param kEmitterRadius = param<&S::radius>("radius", "m", "of the ball or disc").range(above(0));

constexpr Param kEmitterPoint[] = {kEmitterCenter};
constexpr Param kEmitterSphere[] = {kEmitterCenter, kEmitterRadius};
constexpr Param kEmitterDisc[] = {
    kEmitterCenter, kEmitterRadius,
    param<&S::normal>("normal", "", "direction perpendicular to the disc").note("not zero; normalised by the loader"),
};
constexpr Param kEmitterBox[] = {
    kEmitterCenter,
    param<&S::size>("size", "m", "full edge lengths [x, y, z]").range(above(0)),
};

// Collider shapes: every one is scaled, rotated and placed about its center.
constexpr Param kCenter = param<&S::center>(
    "center", "m",
    "where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and "
    "scales about it");
constexpr Param kRotation =
    custom("rotation", "object", "",
           "the shape's orientation about its center, applied before it is placed: `{\"axis\": [x, y, z], \"angle\": "
           "degrees}`, `{\"euler\": [x, y, z]}` (degrees, about the fixed x, then y, then z axes), or `{\"quaternion\": "
           "[w, x, y, z]}` (each -1 to 1, normalised). The resolved scene writes the quaternion.")
        .default_note("none").note("a rotation")
        .fragment(R"({"$ref": "#/$defs/rotation", "default": {"quaternion": [1, 0, 0, 0]}})");
constexpr Param kScale = param<&S::scale>("scale", "1",
                                          "uniform scale about its center, applied to every length of the shape and "
                                          "its children")
                             .range(above(0));
// A plane has no center: it turns and scales about its point.
constexpr Param kPlaneRotation =
    custom("rotation", "object", "",
           "the shape's orientation about its point, applied before it is placed; see the other shapes' `rotation`")
        .default_note("none").note("a rotation")
        .fragment(R"({"$ref": "#/$defs/rotation", "default": {"quaternion": [1, 0, 0, 0]}})");
constexpr Param kPlaneScale =
    param<&S::scale>("scale", "1", "uniform scale about its point, applied to every length of the shape").range(above(0));

constexpr Param kPlane[] = {
    param<&S::center>("point", "m", "a point on the plane, in the parent's frame; the plane turns and scales about it"),
    kPlaneRotation,
    kPlaneScale,
    param<&S::normal>("normal", "", "unit direction pointing into the fluid, in the shape's frame (turned by `rotation`)")
        .note("not zero; normalised by the loader"),
};
constexpr Param kBox[] = {
    kCenter, kRotation, kScale,
    param<&S::size>("size", "m", "full edge lengths [x, y, z] in the shape's frame").range(above(0)),
};
constexpr Param kSphere[] = {
    kCenter, kRotation, kScale,
    param<&S::radius>("radius", "m", "of the ball").range(above(0)),
};
constexpr Param kCylinder[] = {
    kCenter, kRotation, kScale,
    param<&S::radius>("radius", "m", "of the circular section, in the shape's xz plane").range(above(0)),
    param<&S::height>("height", "m", "along the shape's y axis, centred on its center").range(above(0)),
    param<&S::capped>("capped", "", "true: a solid cylinder; false: an open tube (a pipe, a chimney) whose wall is "
                                    "`thickness` thick inside the radius"),
    param<&S::thickness>("thickness", "m", "of the open tube's wall, inward from the radius")
        .range(at_least(0)).derived("one `solver.particle_spacing` (resolved at load)")
        .note("0 = the default; only when not capped"),
};
constexpr Param kCapsule[] = {
    kCenter, kRotation, kScale,
    param<&S::radius>("radius", "m", "of the section and of the end caps").range(above(0)),
    param<&S::height>("height", "m",
                      "between the centres of the two end caps (0 = a sphere); the capsule is height + 2 radius long")
        .range(at_least(0)),
};
constexpr Param kCone[] = {
    kCenter, kRotation, kScale,
    param<&S::radius>("radius", "m", "of the base, at y = -height/2").range(above(0)),
    param<&S::top_radius>("top_radius", "m", "of the top, at y = +height/2; 0 = a pointed cone").range(at_least(0)),
    param<&S::height>("height", "m", "along the shape's y axis, centred on its center").range(above(0)),
};
constexpr Param kTorus[] = {
    kCenter, kRotation, kScale,
    param<&S::radius>("radius", "m", "from the center to the middle of the tube").range(above(0)),
    param<&S::tube_radius>("tube_radius", "m", "of the tube's section").range(above(0)).note("at most `radius`"),
};
constexpr Param kMesh[] = {
    kCenter, kRotation, kScale,
    param<&S::file>("file", "",
                    "the path of a `.obj` or `.stl` file, relative to the scene file's folder (to the current folder "
                    "for a scene not read from a file); the resolved scene holds its absolute path")
        .with(kRequired | kCustom).note("a [mesh](#meshes) file").fragment(R"({"type": "string", "minLength": 1})"),
    param<&S::voxel>("voxel", "m", "the distance field's cell size").range(at_least(0))
        .derived("half the `solver.particle_spacing` (resolved at load)").note("0 = the default"),
    param<&S::thickness>("thickness", "m", "the wall an open (not watertight) mesh is given").range(at_least(0))
        .derived("one `solver.particle_spacing` (resolved at load)").note("0 = the default"),
};

// A combination's shapes: exactly one (a shell's), or 2 to 64.
constexpr Param children(std::string_view doc, bool one) {
  return custom("children", "array", "", doc).with(kRequired)
      .note(one ? "exactly 1 shape" : "2 to 64 shapes")
      .fragment(one ? R"({"type": "array", "items": {"$ref": "#/$defs/collider_shape"}, "minItems": 1, "maxItems": 1})"
                    : R"({"type": "array", "items": {"$ref": "#/$defs/collider_shape"}, "minItems": 2, "maxItems": 64})");
}
constexpr Param kUnion[] = {kCenter, kRotation, kScale,
                            children("the shapes combined, placed in this shape's frame", false)};
constexpr Param kIntersection[] = {kCenter, kRotation, kScale,
                                   children("the shapes combined, placed in this shape's frame", false)};
constexpr Param kDifference[] = {
    kCenter, kRotation, kScale,
    children("the first shape, then the shapes cut out of it, placed in this shape's frame", false)};
constexpr Param kShell[] = {
    kCenter, kRotation, kScale,
    param<&S::thickness>("thickness", "m", "of the wall, inward from the child's surface").range(at_least(0))
        .derived("one `solver.particle_spacing` (resolved at load)").note("0 = the default"),
    param<&S::open>("open", "", "the side of the shell's frame left open (`\"+y\"`: the top, ...); `\"\"` = closed")
        .choices(kOpenSides),
    children("the one shape whose surface the wall follows, placed in this shape's frame", true),
};

constexpr const void* (*kDefaults)() = &detail::defaults_of<ShapeDef>;

constexpr Table kEmitterTables[] = {
    {"emitter_shape.point", "A single point (emitters only).", kEmitterPoint, kDefaults},
    {"emitter_shape.sphere", "A solid ball (emitters).", kEmitterSphere, kDefaults},
    {"emitter_shape.disc", "A flat disc (emitters only): particles appear in its plane.", kEmitterDisc, kDefaults},
    {"emitter_shape.box", "An axis-aligned box (emitters).", kEmitterBox, kDefaults},
};
constexpr Table kColliderTables[] = {
    {"collider_shape.plane", "An infinite plane; the solid is the half-space behind the normal.", kPlane, kDefaults},
    {"collider_shape.box", "A box, axis-aligned in its own frame.", kBox, kDefaults},
    {"collider_shape.sphere", "A solid ball.", kSphere, kDefaults},
    {"collider_shape.cylinder", "A cylinder, its axis along the shape's y: solid, or an open tube.", kCylinder, kDefaults},
    {"collider_shape.capsule", "A cylinder with hemispherical ends, its axis along the shape's y.", kCapsule, kDefaults},
    {"collider_shape.cone", "A solid cone or truncated cone, its axis along the shape's y.", kCone, kDefaults},
    {"collider_shape.torus", "A ring in the shape's xz plane, around its y axis.", kTorus, kDefaults},
    {"collider_shape.mesh",
     "A triangle mesh read from a file (in metres, in the shape's frame), used through a signed distance field.", kMesh,
     kDefaults},
    {"collider_shape.union", "The solid inside any of its children.", kUnion, kDefaults},
    {"collider_shape.intersection", "The solid inside all of its children.", kIntersection, kDefaults},
    {"collider_shape.difference", "The first child less the others.", kDifference, kDefaults},
    {"collider_shape.shell", "A hollow wall inside the surface of its one child, optionally open on one side.", kShell,
     kDefaults},
};

constexpr ShapeKind kEmitterShapes[] = {
    {"point", ShapeType::point, &kEmitterTables[0]},
    {"sphere", ShapeType::sphere, &kEmitterTables[1]},
    {"disc", ShapeType::disc, &kEmitterTables[2]},
    {"box", ShapeType::box, &kEmitterTables[3]},
};
constexpr ShapeKind kColliderShapes[] = {
    {"plane", ShapeType::plane, &kColliderTables[0]},
    {"box", ShapeType::box, &kColliderTables[1]},
    {"sphere", ShapeType::sphere, &kColliderTables[2]},
    {"cylinder", ShapeType::cylinder, &kColliderTables[3]},
    {"capsule", ShapeType::capsule, &kColliderTables[4]},
    {"cone", ShapeType::cone, &kColliderTables[5]},
    {"torus", ShapeType::torus, &kColliderTables[6]},
    {"mesh", ShapeType::mesh, &kColliderTables[7]},
    {"union", ShapeType::csg_union, &kColliderTables[8]},
    {"intersection", ShapeType::csg_intersection, &kColliderTables[9]},
    {"difference", ShapeType::csg_difference, &kColliderTables[10]},
    {"shell", ShapeType::shell, &kColliderTables[11]},
};

}  // namespace

std::span<const ShapeKind> emitter_shapes() { return kEmitterShapes; }
std::span<const ShapeKind> collider_shapes() { return kColliderShapes; }

const ShapeKind* find_shape(std::span<const ShapeKind> kinds, ShapeType type) {
  for (const ShapeKind& k : kinds) {
    if (k.type == type) return &k;
  }
  return nullptr;
}

const ShapeKind* find_shape(std::span<const ShapeKind> kinds, std::string_view name) {
  for (const ShapeKind& k : kinds) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

}  // namespace wisp::params
