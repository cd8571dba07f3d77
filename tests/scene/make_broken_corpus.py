#!/usr/bin/env python3
"""Writes the broken-scene corpus (tests/data/broken/) and its valid base scene.

Each broken file is the valid base scene (tests/data/scenes/base_everything.gltf) with ONE
contract rule broken; EXPECTED.tsv beside them names, per file, the JSON path the loader's
InputError must cite and the section of docs/SCENE_FORMAT.md whose rule the file breaks.
A fourth column "warned" marks a file the contract loads with a warning instead (a flaw that
changes no image, such as NaN in a mesh no node draws): the warning must name that path.
loader_broken_test.cpp loads every file, checks that message, and checks that every section
named exists as a heading of docs/SCENE_FORMAT.md.

Re-run after changing the base scene:  python3 tests/scene/make_broken_corpus.py
"""
import base64
import copy
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data")
BROKEN = os.path.join(DATA, "broken")
SCENES = os.path.join(DATA, "scenes")


class Bin:
    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def view(self, payload, stride=None):
        while len(self.data) % 4:
            self.data.append(0)
        v = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if stride:
            v["byteStride"] = stride
        self.data += payload
        self.views.append(v)
        return len(self.views) - 1

    def accessor(self, fmt, values, component_type, count, type_, normalized=False):
        view = self.view(struct.pack("<" + fmt * len(values), *values))
        a = {"bufferView": view, "componentType": component_type, "count": count, "type": type_}
        if normalized:
            a["normalized"] = True
        self.accessors.append(a)
        return len(self.accessors) - 1


def base_scene():
    b = Bin()
    quad = [-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]
    pos = b.accessor("f", quad, 5126, 4, "VEC3")                        # 0
    nrm = b.accessor("f", [0, 0, 1] * 4, 5126, 4, "VEC3")               # 1
    col = b.accessor("B", [255, 0, 0, 255] * 4, 5121, 4, "VEC4", True)  # 2
    ind = b.accessor("H", [0, 1, 2, 0, 2, 3], 5123, 6, "SCALAR")        # 3
    ppos = b.accessor("f", quad, 5126, 4, "VEC3")                       # 4
    pind = b.accessor("H", [0, 1, 2, 0, 2, 3], 5123, 6, "SCALAR")       # 5
    pcnt = b.accessor("I", [4], 5125, 1, "SCALAR")                      # 6
    ff = "SHADELAB_fixed_function"
    doc = {
        "asset": {"version": "2.0", "generator": "shadelab make_broken_corpus.py"},
        "extensionsUsed": ["KHR_lights_punctual", ff],
        "extensions": {
            ff: {
                "lighting": True,
                "lightModel": {"ambient": [0.2, 0.2, 0.2, 1], "localViewer": False, "twoSide": False},
                "specular": "blinn",
                "colorMaterial": {"face": "front_and_back", "mode": "ambient_and_diffuse"},
                "normalize": True,
                "provokingVertex": "last",
                "fog": {"mode": "linear", "color": [0.5, 0.5, 0.5], "start": 1, "end": 10,
                        "density": 1, "distance": "eye_plane"},
                "background": [0, 0, 0],
            },
            "KHR_lights_punctual": {"lights": [
                {"type": "directional", "name": "sun", "color": [1, 1, 1], "intensity": 1},
                {"type": "spot", "name": "lamp", "spot": {"outerConeAngle": 0.5},
                 "extensions": {ff: {"ambient": [0, 0, 0, 1], "diffuse": [1, 1, 1, 1],
                                     "specular": [1, 1, 1, 1], "attenuation": [1, 0, 0],
                                     "spotExponent": 2, "spotCutoff": 30}}},
            ]},
        },
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2, 3, 4, 5]}],
        "nodes": [
            {"name": "quad", "mesh": 0},
            {"name": "ball", "mesh": 1, "translation": [3, 0, 0],
             "extensions": {ff: {"surface": {"type": "sphere", "center": [0, 0, 0], "radius": 1}}}},
            {"name": "panel", "translation": [0, 3, 0], "rotation": [-0.7071068, 0, 0, 0.7071068],
             "extensions": {ff: {"areaLight": {"size": [1, 0.5], "emulation": [4, 2],
                                               "diffuse": [1, 1, 1, 1], "attenuation": [0, 0, 1]}}}},
            {"name": "cam", "camera": 0, "translation": [0, 0, 6]},
            {"name": "sunNode", "rotation": [-0.3826834, 0, 0, 0.9238795],
             "extensions": {"KHR_lights_punctual": {"light": 0}}},
            {"name": "lampNode", "translation": [0, 0, 4], "extensions": {"KHR_lights_punctual": {"light": 1}}},
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}}],
        "materials": [
            {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1]},
             "extensions": {ff: {"front": {"ambient": [0.2, 0, 0, 1], "diffuse": [1, 0, 0, 1],
                                           "specular": [1, 1, 1, 1], "shininess": 32},
                                 "back": {"diffuse": [0, 0, 1, 1]}}}},
            {"name": "plain", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]}},
        ],
        "meshes": [
            {"name": "Quad", "primitives": [
                {"attributes": {"POSITION": pos, "NORMAL": nrm, "COLOR_0": col}, "indices": ind,
                 "material": 0},
                {"attributes": {"POSITION": ppos}, "indices": pind, "material": 1,
                 "extensions": {ff: {"polygons": pcnt}}},
            ]},
            {"name": "Ball", "primitives": [
                {"attributes": {"POSITION": pos, "NORMAL": nrm}, "indices": ind, "material": 0}]},
        ],
        "accessors": b.accessors,
        "bufferViews": b.views,
    }
    return doc, b.data


def with_buffer(doc, data, byte_length=None):
    d = copy.deepcopy(doc)
    d["buffers"] = [{"byteLength": len(data) if byte_length is None else byte_length,
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode()}]
    return d


def glb(doc, data):
    d = copy.deepcopy(doc)
    d["buffers"] = [{"byteLength": len(data)}]
    j = json.dumps(d).encode()
    while len(j) % 4:
        j += b" "
    binp = bytes(data) + b"\0" * ((4 - len(data) % 4) % 4)
    body = struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(binp), 0x004E4942) + binp
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


FF = "SHADELAB_fixed_function"
L0 = "extensions.KHR_lights_punctual.lights[1].extensions." + FF
POLY = "meshes[0].primitives[1].extensions." + FF + ".polygons"
P0 = "meshes[0].primitives[0]"


def main():
    os.makedirs(BROKEN, exist_ok=True)
    os.makedirs(SCENES, exist_ok=True)
    for f in os.listdir(BROKEN):
        os.remove(os.path.join(BROKEN, f))
    doc, data = base_scene()
    with open(os.path.join(SCENES, "base_everything.gltf"), "w") as f:
        json.dump(with_buffer(doc, data), f, indent=1)
    with open(os.path.join(SCENES, "base_everything.glb"), "wb") as f:
        f.write(glb(doc, data))

    expected = []
    # The section of docs/SCENE_FORMAT.md that the files written next break; set before each
    # group (and inside a group where its files break different sections).
    current = {"section": None}

    def section(s):
        current["section"] = s

    def text(name, content, path, outcome=None):
        assert current["section"], "call section() before writing " + name
        with open(os.path.join(BROKEN, name), "wb") as f:
            f.write(content if isinstance(content, bytes) else content.encode())
        expected.append((name, path, current["section"], outcome))

    def mutate(name, path, edit=None, edit_data=None, byte_length=None, outcome=None):
        d = copy.deepcopy(doc)
        b = bytearray(data)
        if edit:
            edit(d)
        if edit_data:
            edit_data(b)
        text(name, json.dumps(with_buffer(d, b, byte_length), indent=1), path, outcome)

    def setp(d, path, value):
        """Sets d[path] for a path like 'nodes[1].extensions.X.surface.radius'; None deletes."""
        keys = []
        for part in path.split("."):
            while "[" in part:
                k, rest = part.split("[", 1)
                if k:
                    keys.append(k)
                i, part = rest.split("]", 1)
                keys.append(int(i))
            if part:
                keys.append(part)
        for k in keys[:-1]:
            d = d[k]
        if value is None:
            del d[keys[-1]]
        else:
            d[keys[-1]] = value

    def setter(path, value):
        return lambda d: setp(d, path, value)

    # -- the container and the document --
    section("§0.1")
    full = json.dumps(with_buffer(doc, data))
    text("json_truncated.gltf", full[: len(full) // 2], "(JSON)")
    text("json_trailing_comma.gltf", '{"asset": {"version": "2.0"},}', "(JSON)")
    text("json_empty_file.gltf", "", "(JSON)")
    text("json_number_overflow.gltf", full.replace('"radius": 1', '"radius": 1e999'), "(JSON)")
    text("json_array_document.gltf", "[1, 2, 3]", "(JSON)")
    text("json_too_deep.gltf", '{"asset": {"version": "2.0"}, "extras": ' + "[" * 200 + "]" * 200 + "}", "(JSON)")
    mutate("asset_missing.gltf", "asset", setter("asset", None))
    mutate("asset_version_1.gltf", "asset.version", setter("asset.version", "1.0"))
    mutate("extension_required_draco.gltf", "extensionsRequired[0]",
           setter("extensionsRequired", ["KHR_draco_mesh_compression"]))
    g = glb(doc, data)
    text("glb_truncated.glb", g[: len(g) // 2], "GLB header")
    text("glb_header_only.glb", g[:12], "GLB header")
    text("glb_version_1.glb", g[:4] + struct.pack("<I", 1) + g[8:], "GLB header")
    text("glb_json_chunk_overrun.glb", g[:12] + struct.pack("<I", len(g)) + g[16:], "GLB JSON chunk")

    # -- buffers, views, accessors --
    section("§0.2")
    d = copy.deepcopy(doc)
    d["buffers"] = [{"byteLength": len(data), "uri": "no_such_file.bin"}]
    text("buffer_file_missing.gltf", json.dumps(d), "buffers[0].uri")
    d = copy.deepcopy(doc)
    d["buffers"] = [{"byteLength": len(data)}]
    text("buffer_uri_missing.gltf", json.dumps(d), "buffers[0].uri")
    mutate("buffer_data_too_short.gltf", "buffers", byte_length=len(data) + 64)
    mutate("bufferview_buffer_out_of_range.gltf", "bufferViews[0].buffer", setter("bufferViews[0].buffer", 3))
    mutate("bufferview_overruns_buffer.gltf", "bufferViews[2]", setter("bufferViews[2].byteLength", 4096))
    mutate("bufferview_stride_not_multiple_of_4.gltf", "bufferViews[0].byteStride",
           setter("bufferViews[0].byteStride", 6))
    mutate("accessor_stride_smaller_than_element.gltf", "accessors[0]", setter("bufferViews[0].byteStride", 4))
    mutate("accessor_count_overruns_view.gltf", "accessors[0]", setter("accessors[0].count", 40))
    mutate("accessor_offset_overruns_view.gltf", "accessors[1]", setter("accessors[1].byteOffset", 8))
    mutate("accessor_bad_component_type.gltf", "accessors[0].componentType",
           setter("accessors[0].componentType", 5130))
    mutate("accessor_bad_type.gltf", "accessors[3].type", setter("accessors[3].type", "VEC7"))
    mutate("accessor_missing_count.gltf", "accessors[2].count", setter("accessors[2].count", None))
    mutate("accessor_bufferview_out_of_range.gltf", "accessors[1].bufferView", setter("accessors[1].bufferView", 99))

    def sparse_bad(d):
        d["bufferViews"].append({"buffer": 0, "byteOffset": 0, "byteLength": 12})
        v = len(d["bufferViews"]) - 1
        d["accessors"][4]["sparse"] = {"count": 1, "indices": {"bufferView": v, "componentType": 5125},
                                       "values": {"bufferView": v}}
    # The first uint32 of the buffer is the bit pattern of -1.0f: a sparse index past count.
    mutate("sparse_index_out_of_range.gltf", "meshes[0].primitives[1].attributes.POSITION", sparse_bad)

    # -- primitives --
    section("§2")
    mutate("position_missing.gltf", P0 + ".attributes.POSITION", setter(P0 + ".attributes.POSITION", None))
    mutate("position_wrong_type.gltf", P0 + ".attributes.POSITION", setter(P0 + ".attributes.POSITION", 2))
    mutate("normal_accessor_out_of_range.gltf", P0 + ".attributes.NORMAL", setter(P0 + ".attributes.NORMAL", 42))
    mutate("normal_count_mismatch.gltf", P0 + ".attributes.NORMAL", setter(P0 + ".attributes.NORMAL", 6))
    mutate("color_not_normalized.gltf", P0 + ".attributes.COLOR_0", setter("accessors[2].normalized", False))
    mutate("indices_float.gltf", P0 + ".indices", setter(P0 + ".indices", 4))
    mutate("mode_lines.gltf", P0 + ".mode", setter(P0 + ".mode", 1))
    mutate("mode_points.gltf", P0 + ".mode", setter(P0 + ".mode", 0))
    mutate("mode_unknown_9.gltf", P0 + ".mode", setter(P0 + ".mode", 9))
    mutate("material_out_of_range.gltf", P0 + ".material", setter(P0 + ".material", 7))

    def index_past(b):
        off = doc["bufferViews"][3]["byteOffset"]
        struct.pack_into("<H", b, off + 2, 9)
    mutate("index_past_vertex_count.gltf", P0 + ".indices", edit_data=index_past)

    def nan_position(b):
        struct.pack_into("<f", b, doc["bufferViews"][0]["byteOffset"] + 4, float("nan"))
    mutate("position_nan.gltf", P0 + ".attributes.POSITION", edit_data=nan_position)

    def inf_normal(b):
        struct.pack_into("<f", b, doc["bufferViews"][1]["byteOffset"] + 8, float("inf"))
    mutate("normal_infinite.gltf", P0 + ".attributes.NORMAL", edit_data=inf_normal)

    # COLOR_0 becomes float VEC3 on view 4, which no attribute decoded before it reads.
    def nan_color(d):
        d["accessors"][2] = {"bufferView": 4, "componentType": 5126, "count": 4, "type": "VEC3"}
    def nan_color_data(b):
        struct.pack_into("<f", b, doc["bufferViews"][4]["byteOffset"] + 40, float("nan"))
    mutate("color_nan.gltf", P0 + ".attributes.COLOR_0", nan_color, nan_color_data)

    def two_indices(d):
        d["accessors"][3]["count"] = 2
        d["meshes"][0]["primitives"][0]["mode"] = 5
    mutate("strip_too_short.gltf", P0 + ".indices", two_indices)
    mutate("triangles_count_not_multiple_of_3.gltf", P0 + ".indices", setter("accessors[3].count", 5))
    mutate("mesh_without_primitives.gltf", "meshes[1].primitives", setter("meshes[1].primitives", []))

    # A third mesh that no node draws, its POSITION (a new accessor 7 after the buffer's end)
    # holding a NaN: the Khronos validator reports it, the image does not change: a warning.
    def undrawn_mesh(d):
        d["bufferViews"].append({"buffer": 0, "byteOffset": len(data), "byteLength": 36})
        d["accessors"].append({"bufferView": len(d["bufferViews"]) - 1, "componentType": 5126, "count": 3,
                               "type": "VEC3"})
        d["meshes"].append({"name": "Undrawn", "primitives": [{"attributes": {"POSITION": 7}}]})
    def undrawn_nan(b):
        b += struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, float("nan"), 0)
    mutate("undrawn_mesh_position_nan.gltf", "accessors[7]", undrawn_mesh, undrawn_nan, outcome="warned")

    # -- polygons --
    section("§2.1")
    def poly_positions(coords):
        def f(b):
            struct.pack_into("<12f", b, doc["bufferViews"][4]["byteOffset"], *coords)
        return f
    mutate("polygon_not_convex.gltf", POLY, edit_data=poly_positions([-1, -1, 0, 1, -1, 0, 0, -0.5, 0, -1, 1, 0]))
    mutate("polygon_not_planar.gltf", POLY, edit_data=poly_positions([-1, -1, 0, 1, -1, 0, 1, 1, 0.5, -1, 1, 0]))
    mutate("polygon_degenerate.gltf", POLY, edit_data=poly_positions([-1, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 0]))

    def poly_counts(values, count):
        def f(d):
            d["accessors"][6]["count"] = count
        def g(b):
            struct.pack_into("<%dI" % len(values), b, doc["bufferViews"][6]["byteOffset"], *values)
        return f, g
    e, dd = poly_counts([2], 1)
    mutate("polygon_two_vertices.gltf", POLY, e, dd)
    e, dd = poly_counts([5], 1)
    mutate("polygon_counts_do_not_sum.gltf", POLY, e, dd)
    mutate("polygon_accessor_float.gltf", POLY, setter("meshes[0].primitives[1].extensions." + FF + ".polygons", 0))
    # Counts are plain unsigned integers: a normalized unsigned byte would read 4 as 4 / 255.
    mutate("polygon_counts_normalized.gltf", POLY,
           lambda d: d["accessors"][6].update({"componentType": 5121, "normalized": True}))

    # -- surfaces and area lights --
    section("§2.2")
    S = "nodes[1].extensions." + FF + ".surface"
    mutate("surface_radius_zero.gltf", S + ".radius", setter(S + ".radius", 0))
    mutate("surface_radius_negative.gltf", S + ".radius", setter(S + ".radius", -2))
    mutate("surface_unknown_type.gltf", S + ".type", setter(S + ".type", "cone"))
    mutate("surface_torus_minor_missing.gltf", S + ".minor",
           setter(S, {"type": "torus", "center": [0, 0, 0], "axis": [0, 1, 0], "major": 1}))
    mutate("surface_cylinder_axis_zero.gltf", S + ".axis",
           setter(S, {"type": "cylinder", "axis": [0, 0, 0], "radius": 1, "height": 2}))
    mutate("surface_center_string.gltf", S + ".center[1]", setter(S + ".center", [0, "x", 0]))
    section("§4.1")
    A = "nodes[2].extensions." + FF + ".areaLight"
    mutate("area_size_negative.gltf", A + ".size[1]", setter(A + ".size", [1, -0.5]))
    mutate("area_size_missing.gltf", A + ".size", setter(A + ".size", None))
    mutate("area_emulation_zero.gltf", A + ".emulation[0]", setter(A + ".emulation", [0, 2]))
    mutate("area_emulation_fraction.gltf", A + ".emulation[1]", setter(A + ".emulation", [4, 1.5]))
    mutate("area_attenuation_all_zero.gltf", A + ".attenuation", setter(A + ".attenuation", [0, 0, 0]))

    # -- lights --
    section("§4")
    mutate("light_attenuation_all_zero.gltf", L0 + ".attenuation", setter(L0 + ".attenuation", [0, 0, 0]))
    mutate("light_attenuation_negative.gltf", L0 + ".attenuation[1]", setter(L0 + ".attenuation", [1, -1, 0]))
    mutate("light_spot_cutoff_120.gltf", L0 + ".spotCutoff", setter(L0 + ".spotCutoff", 120))
    mutate("light_spot_cutoff_negative.gltf", L0 + ".spotCutoff", setter(L0 + ".spotCutoff", -5))
    mutate("light_spot_exponent_too_big.gltf", L0 + ".spotExponent", setter(L0 + ".spotExponent", 2e6))
    mutate("light_unknown_type.gltf", "extensions.KHR_lights_punctual.lights[0].type",
           setter("extensions.KHR_lights_punctual.lights[0].type", "area"))
    mutate("light_color_wrong_length.gltf", "extensions.KHR_lights_punctual.lights[0].color",
           setter("extensions.KHR_lights_punctual.lights[0].color", [1, 1]))
    mutate("light_index_out_of_range.gltf", "nodes[4].extensions.KHR_lights_punctual.light",
           setter("nodes[4].extensions.KHR_lights_punctual.light", 5))
    mutate("light_spot_object_missing.gltf", "extensions.KHR_lights_punctual.lights[1].spot",
           setter("extensions.KHR_lights_punctual.lights[1].spot", None))
    mutate("light_outer_cone_too_wide.gltf", "extensions.KHR_lights_punctual.lights[1].spot.outerConeAngle",
           setter("extensions.KHR_lights_punctual.lights[1].spot.outerConeAngle", 2.0))
    # KHR_lights_punctual: innerConeAngle < outerConeAngle (the base's outer cone is 0.5).
    mutate("light_inner_cone_equals_outer.gltf", "extensions.KHR_lights_punctual.lights[1].spot.innerConeAngle",
           setter("extensions.KHR_lights_punctual.lights[1].spot.innerConeAngle", 0.5))
    mutate("light_outer_cone_zero.gltf", "extensions.KHR_lights_punctual.lights[1].spot.outerConeAngle",
           setter("extensions.KHR_lights_punctual.lights[1].spot.outerConeAngle", 0))

    # -- materials --
    section("§3")
    M = "materials[0].extensions." + FF
    mutate("material_shininess_negative.gltf", M + ".front.shininess", setter(M + ".front.shininess", -1))
    mutate("material_shininess_too_big.gltf", M + ".shininess", setter(M + ".shininess", 1e7))
    mutate("material_diffuse_three_values.gltf", M + ".back.diffuse", setter(M + ".back.diffuse", [0, 0, 1]))
    mutate("material_front_not_object.gltf", M + ".front", setter(M + ".front", [1, 2]))
    # glTF's material schema bounds both factors to [0, 1] (materials[1] is the plain one).
    mutate("material_base_color_above_one.gltf", "materials[1].pbrMetallicRoughness.baseColorFactor[0]",
           setter("materials[1].pbrMetallicRoughness.baseColorFactor", [1.5, 0.5, 0.5, 1]))
    mutate("material_emissive_negative.gltf", "materials[1].emissiveFactor[2]",
           setter("materials[1].emissiveFactor", [0.5, 0.5, -0.25]))
    ES = "KHR_materials_emissive_strength"
    def emissive_strength(value):
        def f(d):
            d["extensionsUsed"].append(ES)
            d["extensionsRequired"] = [ES]
            d["materials"][1]["emissiveFactor"] = [1, 0.5, 0]
            d["materials"][1]["extensions"] = {ES: {"emissiveStrength": value}}
        return f
    mutate("material_emissive_strength_negative.gltf", "materials[1].extensions." + ES + ".emissiveStrength",
           emissive_strength(-2))
    mutate("material_emissive_strength_string.gltf", "materials[1].extensions." + ES + ".emissiveStrength",
           emissive_strength("bright"))

    # -- root state --
    section("§5")
    R = "extensions." + FF
    mutate("state_specular_foo.gltf", R + ".specular", setter(R + ".specular", "foo"))
    mutate("state_provoking_middle.gltf", R + ".provokingVertex", setter(R + ".provokingVertex", "middle"))
    mutate("state_color_material_bad_mode.gltf", R + ".colorMaterial.mode",
           setter(R + ".colorMaterial.mode", "shininess"))
    mutate("state_color_material_bad_face.gltf", R + ".colorMaterial.face",
           setter(R + ".colorMaterial.face", "both"))
    mutate("state_fog_linear_start_equals_end.gltf", R + ".fog.end", setter(R + ".fog.end", 1))
    mutate("state_fog_depthcue_far_before_near.gltf", R + ".fog.far",
           setter(R + ".fog", {"mode": "depthcue", "near": 5, "far": 2, "nearScale": 1, "farScale": 0}))
    mutate("state_fog_unknown_mode.gltf", R + ".fog.mode", setter(R + ".fog.mode", "fast"))
    mutate("state_fog_density_negative.gltf", R + ".fog.density",
           setter(R + ".fog", {"mode": "exp", "density": -1}))
    mutate("state_lighting_string.gltf", R + ".lighting", setter(R + ".lighting", "yes"))
    mutate("state_ambient_string.gltf", R + ".lightModel.ambient[2]",
           setter(R + ".lightModel.ambient", [0.2, 0.2, "x", 1]))
    mutate("state_background_four_values.gltf", R + ".background", setter(R + ".background", [0, 0, 0, 1]))

    # -- nodes, cameras, scenes --
    section("§0.3")
    mutate("node_mesh_out_of_range.gltf", "nodes[0].mesh", setter("nodes[0].mesh", 9))
    section("§2")  # node transforms
    mutate("node_matrix_and_trs.gltf", "nodes[1].matrix", setter("nodes[1].matrix", [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
    mutate("node_matrix_short.gltf", "nodes[0].matrix", setter("nodes[0].matrix", [1, 0, 0, 0]))
    mutate("node_rotation_zero.gltf", "nodes[2].rotation", setter("nodes[2].rotation", [0, 0, 0, 0]))

    section("§0.3")

    def cycle(d):
        d["nodes"][0]["children"] = [1]
        d["nodes"][1]["children"] = [0]
        d["scenes"][0]["nodes"] = [2, 3]
    mutate("node_cycle.gltf", "nodes[0]", cycle)
    mutate("node_own_child.gltf", "nodes[0].children[0]", setter("nodes[0].children", [0]))
    mutate("scene_lists_child_node.gltf", "scenes[0].nodes[1]",
           lambda d: (setp(d, "nodes[0].children", [1])))
    mutate("scene_without_meshes.gltf", "scenes[0]", setter("scenes[0].nodes", [3, 4]))
    mutate("scene_index_out_of_range.gltf", "scene", setter("scene", 4))
    section("§1")
    mutate("camera_yfov_negative.gltf", "cameras[0].perspective.yfov", setter("cameras[0].perspective.yfov", -1))
    mutate("camera_perspective_missing.gltf", "cameras[0].perspective", setter("cameras[0].perspective", None))
    mutate("camera_zfar_before_znear.gltf", "cameras[0].perspective.zfar", setter("cameras[0].perspective.zfar", 0.05))
    mutate("camera_ortho_xmag_zero.gltf", "cameras[0].orthographic.xmag",
           setter("cameras[0]", {"type": "orthographic",
                                 "orthographic": {"xmag": 0, "ymag": 1, "znear": 0, "zfar": 10}}))

    # -- surface cages (§2.2): a bilinear mesh is made of quads, a subdivision cage has faces.
    section("\u00a72.2")
    cage = mutate
    bilinear = setter(S, {"type": "bilinear"})
    # The Ball keeps one triangle of its quad (Quad's primitive 0 shares the indices).
    cage("surface_bilinear_odd_triangles.gltf", S,
         lambda d: (bilinear(d), setp(d, "accessors[3].count", 3)))

    # The Ball's second triangle (0, 2, 3) becomes (2, 0, 3): it runs the shared edge 2 -> 0
    # the same way as the first, so the two are not one quad's fan.
    def flip_second_triangle(b):
        struct.pack_into("<3H", b, doc["bufferViews"][3]["byteOffset"] + 6, 2, 0, 3)
    cage("surface_bilinear_triangles_do_not_pair.gltf", S, bilinear, flip_second_triangle)

    # The Quad node declares a bilinear surface; its polygon primitive becomes one triangle.
    def polygon_triangle(d):
        d["nodes"][0]["extensions"] = {FF: {"surface": {"type": "bilinear"}}}
        d["accessors"][5]["count"] = 3
    def polygon_count_3(b):
        struct.pack_into("<I", b, doc["bufferViews"][6]["byteOffset"], 3)
    cage("surface_bilinear_polygon_not_quad.gltf", "nodes[0].extensions." + FF + ".surface",
         polygon_triangle, polygon_count_3)

    # A cage without faces cannot be written: a primitive needs at least one triangle, so the
    # Ball's two-vertex primitive is refused where its elements are counted.
    def two_vertex_cage(d):
        setp(d, S, {"type": "subdivision"})
        d["accessors"].append({"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"})
        d["meshes"][1]["primitives"] = [{"attributes": {"POSITION": len(d["accessors"]) - 1}, "material": 0}]
    cage("surface_subdivision_no_faces.gltf", "meshes[1].primitives[0].attributes.POSITION", two_vertex_cage)

    with open(os.path.join(BROKEN, "EXPECTED.tsv"), "w", encoding="utf-8", newline="\n") as f:
        f.write("# file\tJSON path the InputError must name\tsection of docs/SCENE_FORMAT.md the file "
                "breaks (written by tests/scene/make_broken_corpus.py)\n")
        for name, path, sec, outcome in expected:
            f.write("%s\t%s\t%s%s\n" % (name, path, sec, "\t" + outcome if outcome else ""))
    print("wrote %d broken files" % len(expected))


if __name__ == "__main__":
    main()
