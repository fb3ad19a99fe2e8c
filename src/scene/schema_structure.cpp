// The structure of schema/scene.schema.json that is not a table of keys: the
// top level (load.cpp, read_scene), the shapes and rotations
// (load_colliders.cpp, load.cpp) and the two forms of a motion. Every plain
// key comes from its row: {"$table": name} is a whole section, {"$key":
// "table.key"} one row (scene/param_docs.cpp fills them in).
namespace wisp {

extern const char* const kSchemaStructure;
const char* const kSchemaStructure = R"json({
 "$schema": "https://json-schema.org/draft/2020-12/schema",
 "title": "wisp scene",
 "description": "A wisp scene file (JSON). SI units throughout (m, s, kg, K, Pa); angles in degrees. Unknown keys are errors. Besides what this schema says, the loader checks: domain.max > domain.min on every axis; 2 * solver.particle_spacing <= the smallest side of the domain; a fixed time step <= 1 / output.fps; an emitter's stop >= its start; an emitter's composition names one of the scene's compositions; direction vectors (normal, axis) and quaternions are not zero; a composition's species mass fractions add up to 1 and it gives species or molar_mass, not both; a torus's tube_radius <= its radius; the file nests at most 32 levels deep (so combinations of collider shapes at most 14 inside one another); the keyframes of a motion have increasing times; a mesh file exists, is a valid .obj or .stl, and its distance field fits in memory (at most 64 Mi nodes at its voxel). docs/scene-format.md documents every key.",
 "type": "object",
 "properties": {
  "name": {
   "type": "string",
   "minLength": 1,
   "description": "The scene's name; also names the default output folder (out/<name as a slug>). Defaults to the scene file's name without its extension (\"scene\" for a scene not read from a file)."
  },
  "domain": {
   "$table": "domain"
  },
  "ambient": {
   "$table": "ambient"
  },
  "solver": {
   "$table": "solver"
  },
  "compositions": {
   "type": "object",
   "description": "Named compositions (what a smoke is made of), 1 to 255 of them; the key is the name emitters refer to.",
   "minProperties": 1,
   "maxProperties": 255,
   "additionalProperties": {
    "$ref": "#/$defs/composition"
   },
   "default": "$resolved:/compositions"
  },
  "emitters": {
   "type": "array",
   "description": "Sources of particles.",
   "items": {
    "$ref": "#/$defs/emitter"
   },
   "default": []
  },
  "colliders": {
   "type": "array",
   "description": "Solids: obstacles the fluid flows around, or containers it is held inside; at most 250 (combine shapes with \"union\" for more).",
   "items": {
    "$ref": "#/$defs/collider"
   },
   "maxItems": 250,
   "default": []
  },
  "output": {
   "$table": "output"
  }
 },
 "required": [
  "solver"
 ],
 "additionalProperties": false,
 "$defs": {
  "vec3": {
   "type": "array",
   "description": "[x, y, z], three finite numbers.",
   "items": {
    "type": "number"
   },
   "minItems": 3,
   "maxItems": 3
  },
  "composition": {
   "$table": "composition"
  },
  "emitter": {
   "$table": "emitter"
  },
  "collider": {
   "$table": "collider"
  },
  "emitter_shape": {
   "description": "An emitter shape: point, sphere, disc or box (not rotated).",
   "oneOf": [
    {
     "$ref": "#/$defs/point"
    },
    {
     "$ref": "#/$defs/sphere"
    },
    {
     "$ref": "#/$defs/disc"
    },
    {
     "$ref": "#/$defs/box"
    }
   ]
  },
  "point": {
   "type": "object",
   "description": "A single point (emitters only).",
   "properties": {
    "type": {
     "const": "point"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "sphere": {
   "type": "object",
   "description": "A solid ball (emitters).",
   "properties": {
    "type": {
     "const": "sphere"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "disc": {
   "type": "object",
   "description": "A flat disc (emitters only): particles appear in its plane.",
   "properties": {
    "type": {
     "const": "disc"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m."
    },
    "normal": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      1,
      0
     ],
     "description": "Direction perpendicular to the disc; not zero; normalised by the loader."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "box": {
   "type": "object",
   "description": "An axis-aligned box (emitters).",
   "properties": {
    "type": {
     "const": "box"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m."
    },
    "size": {
     "type": "array",
     "description": "m, full edge lengths [x, y, z], each > 0.",
     "items": {
      "type": "number",
      "exclusiveMinimum": 0
     },
     "minItems": 3,
     "maxItems": 3,
     "default": [
      0.1,
      0.1,
      0.1
     ]
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "collider_shape": {
   "description": "A collider shape: plane, box, sphere, cylinder (capped or open), capsule, cone, torus, mesh, or a combination of shapes (union, intersection, difference, shell). Each is given in its own frame (axis y, centred on its center), then scaled, rotated and placed; children are placed in their parent's frame.",
   "oneOf": [
    {
     "$ref": "#/$defs/plane"
    },
    {
     "$ref": "#/$defs/collider_box"
    },
    {
     "$ref": "#/$defs/collider_sphere"
    },
    {
     "$ref": "#/$defs/cylinder"
    },
    {
     "$ref": "#/$defs/open_cylinder"
    },
    {
     "$ref": "#/$defs/capsule"
    },
    {
     "$ref": "#/$defs/cone"
    },
    {
     "$ref": "#/$defs/torus"
    },
    {
     "$ref": "#/$defs/mesh"
    },
    {
     "$ref": "#/$defs/union"
    },
    {
     "$ref": "#/$defs/intersection"
    },
    {
     "$ref": "#/$defs/difference"
    },
    {
     "$ref": "#/$defs/shell"
    }
   ]
  },
  "plane": {
   "type": "object",
   "description": "An infinite plane; the solid is the half-space behind the normal.",
   "properties": {
    "type": {
     "const": "plane"
    },
    "point": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, a point on the plane, in the parent's frame; the plane turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its point, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its point, applied to every length of the shape."
    },
    "normal": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      1,
      0
     ],
     "description": "Unit direction pointing into the fluid, in the shape's frame (turned by rotation); not zero; normalised by the loader."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "collider_box": {
   "type": "object",
   "description": "A box, axis-aligned in its own frame.",
   "properties": {
    "type": {
     "const": "box"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "size": {
     "type": "array",
     "description": "m, full edge lengths [x, y, z] in the shape's frame, each > 0.",
     "items": {
      "type": "number",
      "exclusiveMinimum": 0
     },
     "minItems": 3,
     "maxItems": 3,
     "default": [
      0.1,
      0.1,
      0.1
     ]
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "collider_sphere": {
   "type": "object",
   "description": "A solid ball.",
   "properties": {
    "type": {
     "const": "sphere"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "cylinder": {
   "type": "object",
   "description": "A solid cylinder with flat ends, its axis along the shape's y.",
   "properties": {
    "type": {
     "const": "cylinder"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m, of the circular section, in the shape's xz plane."
    },
    "height": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.2,
     "description": "m, along the shape's y axis, centred on its center."
    },
    "capped": {
     "type": "boolean",
     "const": true,
     "default": true,
     "description": "true (the default): a solid cylinder; false: an open tube (the open-cylinder form, which also takes a thickness)."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "open_cylinder": {
   "type": "object",
   "description": "An open tube (capped false): a wall inside the radius, open at both ends, its axis along the shape's y.",
   "properties": {
    "type": {
     "const": "cylinder"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m, of the circular section, in the shape's xz plane."
    },
    "height": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.2,
     "description": "m, along the shape's y axis, centred on its center."
    },
    "capped": {
     "type": "boolean",
     "const": false,
     "description": "Required false for an open tube."
    },
    "thickness": {
     "type": "number",
     "minimum": 0,
     "description": "m, of the tube's wall, inward from the radius; 0 or left out: one solver.particle_spacing (resolved at load)."
    }
   },
   "required": [
    "type",
    "capped"
   ],
   "additionalProperties": false
  },
  "capsule": {
   "type": "object",
   "description": "A cylinder with hemispherical ends, its axis along the shape's y.",
   "properties": {
    "type": {
     "const": "capsule"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m, of the section and of the end caps."
    },
    "height": {
     "type": "number",
     "minimum": 0,
     "default": 0.2,
     "description": "m, between the centres of the two end caps (0 = a sphere); the capsule is height + 2 radius long."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "cone": {
   "type": "object",
   "description": "A solid cone or truncated cone, its axis along the shape's y.",
   "properties": {
    "type": {
     "const": "cone"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m, of the base, at y = -height/2."
    },
    "top_radius": {
     "type": "number",
     "minimum": 0,
     "default": 0,
     "description": "m, of the top, at y = +height/2; 0 = a pointed cone."
    },
    "height": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.2,
     "description": "m, along the shape's y axis, centred on its center."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "torus": {
   "type": "object",
   "description": "A ring in the shape's xz plane, around its y axis.",
   "properties": {
    "type": {
     "const": "torus"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.1,
     "description": "m, from the center to the middle of the tube."
    },
    "tube_radius": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 0.02,
     "description": "m, of the tube's section; at most radius."
    }
   },
   "required": [
    "type"
   ],
   "additionalProperties": false
  },
  "mesh": {
   "type": "object",
   "description": "A triangle mesh read from a file (in metres, in the shape's frame), used through a signed distance field.",
   "properties": {
    "type": {
     "const": "mesh"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "file": {
     "type": "string",
     "minLength": 1,
     "description": "Required: the path of a .obj or .stl file, relative to the scene file's folder (to the current folder for a scene not read from a file); the resolved scene holds its absolute path."
    },
    "voxel": {
     "type": "number",
     "minimum": 0,
     "description": "m, the distance field's cell size; 0 or left out: half the solver.particle_spacing (resolved at load)."
    },
    "thickness": {
     "type": "number",
     "minimum": 0,
     "description": "m, the wall an open (not watertight) mesh is given; 0 or left out: one solver.particle_spacing (resolved at load)."
    }
   },
   "required": [
    "type",
    "file"
   ],
   "additionalProperties": false
  },
  "union": {
   "type": "object",
   "description": "The solid inside any of its children.",
   "properties": {
    "type": {
     "const": "union"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "children": {
     "type": "array",
     "description": "The shapes combined, 2 to 64, placed in this shape's frame.",
     "items": {
      "$ref": "#/$defs/collider_shape"
     },
     "minItems": 2,
     "maxItems": 64
    }
   },
   "required": [
    "type",
    "children"
   ],
   "additionalProperties": false
  },
  "intersection": {
   "type": "object",
   "description": "The solid inside all of its children.",
   "properties": {
    "type": {
     "const": "intersection"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "children": {
     "type": "array",
     "description": "The shapes combined, 2 to 64, placed in this shape's frame.",
     "items": {
      "$ref": "#/$defs/collider_shape"
     },
     "minItems": 2,
     "maxItems": 64
    }
   },
   "required": [
    "type",
    "children"
   ],
   "additionalProperties": false
  },
  "difference": {
   "type": "object",
   "description": "The first child less the others.",
   "properties": {
    "type": {
     "const": "difference"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "children": {
     "type": "array",
     "description": "The first shape, then 1 to 63 shapes cut out of it, placed in this shape's frame.",
     "items": {
      "$ref": "#/$defs/collider_shape"
     },
     "minItems": 2,
     "maxItems": 64
    }
   },
   "required": [
    "type",
    "children"
   ],
   "additionalProperties": false
  },
  "shell": {
   "type": "object",
   "description": "A hollow wall inside the surface of its one child, optionally open on one side.",
   "properties": {
    "type": {
     "const": "shell"
    },
    "center": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, where the shape's own origin is placed, in the parent's frame (the world for a collider's shape); it turns and scales about it."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "The shape's orientation about its center, applied before it is placed; the identity if left out."
    },
    "scale": {
     "type": "number",
     "exclusiveMinimum": 0,
     "default": 1,
     "description": "Dimensionless uniform scale about its center, applied to every length of the shape and its children."
    },
    "thickness": {
     "type": "number",
     "minimum": 0,
     "description": "m, of the wall, inward from the child's surface; 0 or left out: one solver.particle_spacing (resolved at load)."
    },
    "open": {
     "enum": [
      "",
      "+x",
      "-x",
      "+y",
      "-y",
      "+z",
      "-z"
     ],
     "default": "",
     "description": "The side of the shell's frame left open (\"+y\": the top, ...); \"\" = closed."
    },
    "children": {
     "type": "array",
     "description": "Exactly one shape, whose surface the wall follows, placed in this shape's frame.",
     "items": {
      "$ref": "#/$defs/collider_shape"
     },
     "minItems": 1,
     "maxItems": 1
    }
   },
   "required": [
    "type",
    "children"
   ],
   "additionalProperties": false
  },
  "rotation": {
   "description": "A rotation, one of: {\"axis\": [x, y, z], \"angle\": degrees}, {\"euler\": [x, y, z]} or {\"quaternion\": [w, x, y, z]}. The resolved scene writes a quaternion.",
   "oneOf": [
    {
     "type": "object",
     "description": "A rotation by an angle about an axis, right-handed.",
     "properties": {
      "axis": {
       "$ref": "#/$defs/vec3",
       "description": "Direction of the axis; not zero; normalised by the loader."
      },
      "angle": {
       "type": "number",
       "description": "Degrees, right-handed about the axis; 0 if left out."
      }
     },
     "required": [
      "axis"
     ],
     "additionalProperties": false
    },
    {
     "type": "object",
     "description": "Euler angles.",
     "properties": {
      "euler": {
       "$ref": "#/$defs/vec3",
       "description": "Degrees about the fixed x, then y, then z axes (the same as about the body's z, y', x'' in that order)."
      }
     },
     "required": [
      "euler"
     ],
     "additionalProperties": false
    },
    {
     "type": "object",
     "description": "A unit quaternion.",
     "properties": {
      "quaternion": {
       "type": "array",
       "description": "[w, x, y, z], each -1 to 1; not zero; normalised by the loader.",
       "items": {
        "type": "number",
        "minimum": -1,
        "maximum": 1
       },
       "minItems": 4,
       "maxItems": 4
      }
     },
     "required": [
      "quaternion"
     ],
     "additionalProperties": false
    }
   ]
  },
  "motion": {
   "description": "Kinematic motion of a collider: constant velocities, or keyframes (then without velocities).",
   "oneOf": [
    {
     "type": "object",
     "description": "Constant linear and angular velocity from time 0.",
     "properties": {
      "velocity": {
       "$key": "collider.motion.velocity"
      },
      "angular_velocity": {
       "$key": "collider.motion.angular_velocity"
      },
      "pivot": {
       "$key": "collider.motion.pivot"
      },
      "interpolation": {
       "$key": "collider.motion.interpolation"
      }
     },
     "additionalProperties": false
    },
    {
     "type": "object",
     "description": "Poses at given times, interpolated between them and held before the first and after the last.",
     "properties": {
      "velocity": {
       "type": "array",
       "const": [
        0,
        0,
        0
       ],
       "description": "m/s; [0, 0, 0] or left out beside keyframes."
      },
      "angular_velocity": {
       "type": "array",
       "const": [
        0,
        0,
        0
       ],
       "description": "rad/s; [0, 0, 0] or left out beside keyframes."
      },
      "pivot": {
       "$key": "collider.motion.pivot"
      },
      "keyframes": {
       "type": "array",
       "description": "1 to 10000 keyframes in increasing time.",
       "items": {
        "$ref": "#/$defs/keyframe"
       },
       "minItems": 1,
       "maxItems": 10000
      },
      "interpolation": {
       "$key": "collider.motion.interpolation"
      }
     },
     "required": [
      "keyframes"
     ],
     "additionalProperties": false
    }
   ]
  },
  "keyframe": {
   "type": "object",
   "description": "The collider's pose at one time, relative to its rest pose.",
   "properties": {
    "time": {
     "type": "number",
     "minimum": 0,
     "description": "s, required; later than the keyframe before."
    },
    "position": {
     "$ref": "#/$defs/vec3",
     "default": [
      0,
      0,
      0
     ],
     "description": "m, offset of the collider from its rest position."
    },
    "rotation": {
     "$ref": "#/$defs/rotation",
     "default": {
      "quaternion": [
       1,
       0,
       0,
       0
      ]
     },
     "description": "Rotation about the pivot from the rest pose; the identity if left out."
    }
   },
   "required": [
    "time"
   ],
   "additionalProperties": false
  }
 }
})json";

}  // namespace wisp
