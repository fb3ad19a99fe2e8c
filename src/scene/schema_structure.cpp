// The structure of schema/scene.schema.json that is not a table of keys: the
// top level (load.cpp, read_scene), the lists of shape types and the two
// forms of a cylinder, rotations (load_colliders.cpp) and the two forms of a
// motion. Every plain key comes from its row: {"$table": name} is a whole
// section, {"$shape": name} one shape type, {"$key": "table.key"} one row
// (scene/param_docs.cpp fills them in).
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
  "face": {
   "description": "A face of the domain: a wall, an outflow (particles leave at the ambient pressure), or an inflow of air at a velocity (ambient.air only).",
   "oneOf": [
    {
     "enum": ["wall", "outflow"]
    },
    {
     "type": "object",
     "properties": {
      "type": {"const": "inflow"},
      "velocity": {"$ref": "#/$defs/vec3", "description": "m/s, of the air entering"}
     },
     "required": ["type", "velocity"],
     "additionalProperties": false
    }
   ]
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
   "$shape": "emitter_shape.point"
  },
  "sphere": {
   "$shape": "emitter_shape.sphere"
  },
  "disc": {
   "$shape": "emitter_shape.disc"
  },
  "box": {
   "$shape": "emitter_shape.box"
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
   "$shape": "collider_shape.plane"
  },
  "collider_box": {
   "$shape": "collider_shape.box"
  },
  "collider_sphere": {
   "$shape": "collider_shape.sphere"
  },
  "cylinder": {
   "$shape": "collider_shape.cylinder",
   "$patch": {
    "description": "A solid cylinder with flat ends, its axis along the shape's y.",
    "properties": {
     "capped": {
      "const": true,
      "description": "true (the default): a solid cylinder; false: an open tube (the open-cylinder form, which also takes a thickness)."
     },
     "thickness": null
    }
   }
  },
  "open_cylinder": {
   "$shape": "collider_shape.cylinder",
   "$patch": {
    "description": "An open tube (capped false): a wall inside the radius, open at both ends, its axis along the shape's y.",
    "properties": {
     "capped": {
      "const": false,
      "default": null,
      "description": "Required false for an open tube."
     }
    },
    "required": [
     "type",
     "capped"
    ]
   }
  },
  "capsule": {
   "$shape": "collider_shape.capsule"
  },
  "cone": {
   "$shape": "collider_shape.cone"
  },
  "torus": {
   "$shape": "collider_shape.torus"
  },
  "mesh": {
   "$shape": "collider_shape.mesh"
  },
  "union": {
   "$shape": "collider_shape.union"
  },
  "intersection": {
   "$shape": "collider_shape.intersection"
  },
  "difference": {
   "$shape": "collider_shape.difference"
  },
  "shell": {
   "$shape": "collider_shape.shell"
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
