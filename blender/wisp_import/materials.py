"""Materials: the colliders' surfaces by their wisp material, the smoke's
Principled Volume and the particles' colour.

wisp's materials (`wisp presets`) are physical (friction, heat transfer,
porosity), not visual: the colours below are this add-on's reading of what
each material is, in linear RGB. wisp's own renderer draws every collider
grey; that grey is the `default` material's colour here."""

import bpy

# name: (base colour, metallic, roughness, transmission, alpha)
COLLIDER_LOOKS = {
    "default":         ((0.55, 0.56, 0.58), 0.0, 0.5, 0.0, 1.0),   # painted or plastic
    "smooth":          ((0.62, 0.62, 0.64), 0.0, 0.25, 0.0, 1.0),
    "rough":           ((0.42, 0.36, 0.32), 0.0, 0.95, 0.0, 1.0),  # brick
    "glass":           ((0.92, 0.96, 0.96), 0.0, 0.02, 1.0, 1.0),
    "polished_steel":  ((0.78, 0.78, 0.80), 1.0, 0.12, 0.0, 1.0),
    "wood":            ((0.42, 0.26, 0.13), 0.0, 0.6, 0.0, 1.0),
    "concrete":        ((0.48, 0.47, 0.45), 0.0, 0.95, 0.0, 1.0),
    "fabric_mesh":     ((0.30, 0.34, 0.42), 0.0, 0.9, 0.0, 0.5),   # half open: see-through
    "ice":             ((0.80, 0.90, 1.00), 0.0, 0.08, 0.8, 1.0),
    "hot_plate":       ((0.10, 0.09, 0.09), 0.8, 0.35, 0.0, 1.0),  # dark cast iron
    "charcoal_filter": ((0.05, 0.05, 0.05), 0.0, 1.0, 0.0, 0.8),
}
CONTAINER_ALPHA = 0.3  # a container holds the smoke: its walls are see-through, so the smoke shows


def _principled(nodes):
    for n in nodes:
        if n.type == "BSDF_PRINCIPLED":
            return n
    return nodes.new("ShaderNodeBsdfPrincipled")


def _set(node, names, value):
    """Sets the first of the input names the node has (they were renamed in Blender 4)."""
    for name in names:
        if name in node.inputs:
            node.inputs[name].default_value = value
            return


def collider_material(material_name, container):
    """A surface material for a collider of wisp material `material_name`."""
    look = COLLIDER_LOOKS.get(material_name, COLLIDER_LOOKS["default"])
    colour, metallic, roughness, transmission, alpha = look
    if container:
        alpha = min(alpha, CONTAINER_ALPHA)
    key = f"wisp {material_name}" + (" container" if container else "")
    mat = bpy.data.materials.get(key)
    if mat is not None:
        return mat
    mat = bpy.data.materials.new(key)
    mat.use_nodes = True
    bsdf = _principled(mat.node_tree.nodes)
    _set(bsdf, ["Base Color"], (*colour, 1.0))
    _set(bsdf, ["Metallic"], metallic)
    _set(bsdf, ["Roughness"], roughness)
    _set(bsdf, ["Transmission", "Transmission Weight"], transmission)
    _set(bsdf, ["Alpha"], alpha)
    if alpha < 1.0:
        mat.blend_method = "BLEND"  # EEVEE; Cycles reads Alpha as it is
    mat.diffuse_color = (*colour, alpha)  # the viewport's solid mode
    return mat


def smoke_optics(scene, stats):
    """The smoke's extinction (m^2/kg), albedo and colour: the compositions
    that carry aerosol, weighted by the airborne aerosol mass of each in the
    run's last frame that has some (stats.jsonl), else equally."""
    comps = scene.get("compositions", {})
    weights = {}
    for line in reversed(stats):
        masses = line.get("aerosol_mass") or {}
        if any(m > 0 for m in masses.values()):
            weights = {k: m for k, m in masses.items() if k in comps and m > 0}
            break
    if not weights:
        carrying = [k for k, c in comps.items()
                    if c.get("aerosol", {}).get("loading", 0) > 0 or c.get("aerosol", {}).get("evaporation_rate", 0) > 0]
        weights = {k: 1.0 for k in (carrying or list(comps))}
    total = sum(weights.values()) or 1.0
    ext = sum(w * comps[k].get("extinction", 4400.0) for k, w in weights.items()) / total
    # Albedo and colour weighted by each one's share of the extinction, as scattering adds.
    ext_w = {k: w * comps[k].get("extinction", 4400.0) for k, w in weights.items()}
    ext_total = sum(ext_w.values()) or 1.0
    albedo = sum(w * comps[k].get("albedo", 0.9) for k, w in ext_w.items()) / ext_total
    colour = [sum(w * comps[k].get("color", (0.8, 0.8, 0.8))[c] for k, w in ext_w.items()) / ext_total
              for c in range(3)]
    return ext, albedo, colour


def smoke_material(name, extinction, albedo, colour, emission_scale=1.0):
    """A Principled Volume as wisp's renderer shades the smoke: the `density`
    grid (kg/m^3 of aerosol) times the extinction (m^2/kg) is the extinction
    coefficient (1/m); the scattering colour is albedo x colour, with no
    extra absorption colour, so that extinction is the same in every channel.
    Emission is the `temperature` grid's blackbody radiation (Blackbody
    Intensity 1, Temperature 1 x the grid in K), tinted by the absorption
    coefficient k (1 - albedo) x density (Kirchhoff's law: a medium emits
    where it absorbs) and by `emission_scale` (1 = physical, at which smoke
    below about 800 K does not visibly glow)."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    for n in list(nodes):
        if n.type != "OUTPUT_MATERIAL":
            nodes.remove(n)
    out = next(n for n in nodes if n.type == "OUTPUT_MATERIAL")
    vol = nodes.new("ShaderNodeVolumePrincipled")
    vol.location = (-300, 0)
    _set(vol, ["Color"], (*[albedo * c for c in colour], 1.0))
    _set(vol, ["Density"], extinction)
    _set(vol, ["Absorption Color"], (0.0, 0.0, 0.0, 1.0))
    vol.inputs["Density Attribute"].default_value = "density"
    vol.inputs["Temperature Attribute"].default_value = "temperature"
    _set(vol, ["Temperature"], 1.0)
    _set(vol, ["Blackbody Intensity"], 1.0)
    # Blackbody tint = emission_scale x k (1 - albedo) x density
    attr = nodes.new("ShaderNodeAttribute")
    attr.attribute_name = "density"
    attr.location = (-700, -200)
    scale = nodes.new("ShaderNodeMath")
    scale.operation = "MULTIPLY"
    scale.inputs[1].default_value = emission_scale * extinction * (1.0 - albedo)
    scale.location = (-500, -200)
    links.new(attr.outputs["Fac"], scale.inputs[0])
    links.new(scale.outputs["Value"], vol.inputs["Blackbody Tint"])
    links.new(vol.outputs["Volume"], out.inputs["Volume"])
    return mat


def ground_material(colour):
    """wisp's ground: a diffuse surface of render.ground_color (without the checker)."""
    mat = bpy.data.materials.new("wisp ground")
    mat.use_nodes = True
    bsdf = _principled(mat.node_tree.nodes)
    _set(bsdf, ["Base Color"], (*colour, 1.0))
    _set(bsdf, ["Roughness"], 1.0)
    mat.diffuse_color = (*colour, 1.0)
    return mat


def points_material(name):
    """A diffuse surface coloured by the points' `point_color` attribute."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = _principled(nodes)
    attr = nodes.new("ShaderNodeAttribute")
    attr.attribute_name = "point_color"
    attr.location = (-400, 200)
    links.new(attr.outputs["Color"], bsdf.inputs["Base Color"])
    _set(bsdf, ["Roughness"], 0.8)
    return mat
