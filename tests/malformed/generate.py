#!/usr/bin/env python3
"""tests/malformed/generate.py OUTDIR — writes the malformed-input corpus (docs/robustness.md).

Each input is built here from a small valid file broken in one place: glTF (.gltf), GLB, 3DS and
case JSON. OUTDIR/manifest.tsv lists, per input: name, the lockstep subcommand that reads it
(render or lint), and the file name. tests/malformed/expected.tsv holds the exact exit code and
stderr of each (tests/malformed/run.sh compares them). The same files seed the fuzzers.
"""
import base64
import copy
import json
import os
import struct
import sys

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
manifest = []


def emit(name, data, cmd="render"):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
    manifest.append((name.rsplit(".", 1)[0], cmd, name))


# ------------------------------------------------------------------ glTF

def f32(*v):
    return struct.pack("<%df" % len(v), *v)


def u16(*v):
    return struct.pack("<%dH" % len(v), *v)


class Gltf:
    """A valid one-triangle file: POSITION (3 x VEC3 float) at 0, u16 indices at 36."""

    def __init__(self):
        self.bin = bytearray(f32(0, 0, 0, 1, 0, 0, 0, 1, 0) + u16(0, 1, 2) + b"\0\0")
        self.doc = {
            "asset": {"version": "2.0"},
            "scene": 0,
            "scenes": [{"nodes": [0]}],
            "nodes": [{"name": "tri", "mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
            "accessors": [
                {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
            ],
            "bufferViews": [
                {"buffer": 0, "byteOffset": 0, "byteLength": 36},
                {"buffer": 0, "byteOffset": 36, "byteLength": 6},
            ],
        }

    def add_view(self, data):
        while len(self.bin) % 4:
            self.bin.append(0)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)})
        self.bin += data
        return len(self.doc["bufferViews"]) - 1

    def add_accessor(self, data, ct, typ, count):
        self.doc["accessors"].append({"bufferView": self.add_view(data), "componentType": ct, "count": count, "type": typ})
        return len(self.doc["accessors"]) - 1

    def text(self):
        d = copy.deepcopy(self.doc)
        if "buffers" not in d:
            d["buffers"] = [{"byteLength": len(self.bin),
                             "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.bin)).decode()}]
        return json.dumps(d, indent=1)

    def glb(self):
        d = copy.deepcopy(self.doc)
        b = bytes(self.bin)
        while len(b) % 4:
            b += b"\0"
        d.setdefault("buffers", [{"byteLength": len(b)}])
        js = json.dumps(d).encode()
        while len(js) % 4:
            js += b" "
        total = 12 + 8 + len(js) + 8 + len(b)
        return (b"glTF" + struct.pack("<II", 2, total) + struct.pack("<I", len(js)) + b"JSON" + js +
                struct.pack("<I", len(b)) + b"BIN\0" + b)


PNG_1x1 = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==")


def gltf(name, mutate):
    g = Gltf()
    r = mutate(g)
    emit(name + ".gltf", r if isinstance(r, (str, bytes)) else g.text())


def anim(g, times, values, path="translation", interp=None):
    i = g.add_accessor(f32(*times), 5126, "SCALAR", len(times))
    o = g.add_accessor(f32(*values), 5126, "VEC3" if path != "rotation" else "VEC4",
                       len(values) // (3 if path != "rotation" else 4))
    s = {"input": i, "output": o}
    if interp:
        s["interpolation"] = interp
    return {"samplers": [s], "channels": [{"sampler": 0, "target": {"node": 0, "path": path}}]}


def with_texture(g, extra_material=None):
    v = g.add_view(PNG_1x1)
    g.doc["images"] = [{"bufferView": v, "mimeType": "image/png"}]
    g.doc["textures"] = [{"source": 0}]
    uv = g.add_accessor(f32(0, 0, 1, 0, 0, 1), 5126, "VEC2", 3)
    g.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv
    m = {"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}
    m.update(extra_material or {})
    g.doc["materials"] = [m]
    g.doc["meshes"][0]["primitives"][0]["material"] = 0
    return v


def set_(path, value):
    def f(g):
        d = g.doc
        for k in path[:-1]:
            d = d[k]
        d[path[-1]] = value
    return f


# crashes and aborts of issue 12
gltf("gltf-number-overflow", lambda g: g.text().replace('"count": 3', '"count": 1e999', 1))
gltf("gltf-extras-nested-15000", lambda g: g.text().replace('"name": "tri"', '"name": "tri", "extras": ' + "[" * 15000 + "]" * 15000, 1))
def image_offset_near_4g(g):
    v = with_texture(g)
    g.doc["bufferViews"][v]["byteOffset"] = 4294967200
gltf("gltf-image-offset-near-4g", image_offset_near_4g)
def image_past_buffer(g):
    v = with_texture(g)
    g.doc["bufferViews"][v]["byteLength"] = 4000
gltf("gltf-image-view-past-buffer", image_past_buffer)
def image_view_missing(g):
    with_texture(g)
    g.doc["images"][0]["bufferView"] = 17
gltf("gltf-image-view-missing", image_view_missing)
# accepted as valid before issue 12
def sparse_past_count(g):
    iv = g.add_view(u16(1, 9))
    vv = g.add_view(f32(0, 0, 1, 0, 0, 2))
    g.doc["accessors"][0]["sparse"] = {"count": 2, "indices": {"bufferView": iv, "componentType": 5123},
                                       "values": {"bufferView": vv}}
gltf("gltf-sparse-index-past-count", sparse_past_count)
def sparse_not_increasing(g):
    iv = g.add_view(u16(2, 1))
    vv = g.add_view(f32(0, 0, 1, 0, 0, 2))
    g.doc["accessors"][0]["sparse"] = {"count": 2, "indices": {"bufferView": iv, "componentType": 5123},
                                       "values": {"bufferView": vv}}
gltf("gltf-sparse-not-increasing", sparse_not_increasing)
gltf("gltf-asset-version-1", set_(["asset", "version"], "1.0"))
gltf("gltf-asset-version-3", set_(["asset", "version"], "3.0"))
gltf("gltf-asset-version-number", set_(["asset", "version"], 2.0))
gltf("gltf-asset-minversion-2-1", set_(["asset", "minVersion"], "2.1"))
gltf("gltf-no-asset", lambda g: g.doc.pop("asset") and None)
gltf("gltf-bufferview-string", set_(["accessors", 0, "bufferView"], "x"))
gltf("gltf-mesh-string", set_(["nodes", 0, "mesh"], "0"))
gltf("gltf-byteoffset-negative", set_(["bufferViews", 1, "byteOffset"], -4))
gltf("gltf-accessor-byteoffset-negative", set_(["accessors", 0, "byteOffset"], -12))
gltf("gltf-count-float", set_(["accessors", 0, "count"], 3.5))
gltf("gltf-count-string", set_(["accessors", 0, "count"], "3"))
gltf("gltf-componenttype-missing", lambda g: g.doc["accessors"][0].pop("componentType") and None)
gltf("gltf-type-number", set_(["accessors", 0, "type"], 3))
gltf("gltf-children-string", set_(["nodes", 0, "children"], "1"))
gltf("gltf-children-negative", set_(["nodes", 0, "children"], [-1]))
gltf("gltf-scene-nodes-float", set_(["scenes", 0, "nodes"], [0.5]))
gltf("gltf-translation-string", set_(["nodes", 0, "translation"], ["1", 0, 0]))
gltf("gltf-matrix-object", set_(["nodes", 0, "matrix"], {"a": 1}))
gltf("gltf-attribute-string", set_(["meshes", 0, "primitives", 0, "attributes", "POSITION"], "0"))
gltf("gltf-primitive-mode-9", set_(["meshes", 0, "primitives", 0, "mode"], 9))
gltf("gltf-nodes-not-array", set_(["nodes"], {"0": {}}))
gltf("gltf-node-not-object", set_(["nodes", 0], 5))
gltf("gltf-bytestride-2", set_(["bufferViews", 0, "byteStride"], 2))
gltf("gltf-bytelength-zero", set_(["bufferViews", 0, "byteLength"], 0))
gltf("gltf-buffer-bytelength-string", lambda g: (g.doc.__setitem__("buffers", [{"byteLength": "44", "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(g.bin)).decode()}]), None)[1])
gltf("gltf-doublesided-string", lambda g: (g.doc.__setitem__("materials", [{"doubleSided": "yes"}]), None)[1])
gltf("gltf-basecolor-string", lambda g: (g.doc.__setitem__("materials", [{"pbrMetallicRoughness": {"baseColorFactor": [1, 1, "1", 1]}}]), None)[1])
gltf("gltf-sampler-filter-string", lambda g: (with_texture(g), g.doc.__setitem__("samplers", [{"magFilter": "LINEAR"}]), None)[2])
gltf("gltf-extensions-required-draco", lambda g: (g.doc.__setitem__("extensionsUsed", ["KHR_draco_mesh_compression"]), g.doc.__setitem__("extensionsRequired", ["KHR_draco_mesh_compression"]), None)[2])
gltf("gltf-extensions-used-not-array", set_(["extensionsUsed"], "KHR_materials_unlit"))
# memory and size limits
gltf("gltf-16m-elements-64-primitives", lambda g: (
    g.doc["accessors"].append({"componentType": 5126, "count": 16000000, "type": "VEC3"}),
    g.doc["meshes"].__setitem__(0, {"primitives": [{"attributes": {"POSITION": 2}, "mode": 0, "material": k} for k in range(64)]}),
    g.doc.__setitem__("materials", [{} for _ in range(64)]), None)[3])
gltf("gltf-too-many-nodes", lambda g: (g.doc.__setitem__("nodes", [{"name": "tri", "mesh": 0}] + [{} for _ in range(100001)]), None)[1])
gltf("gltf-count-past-limit", set_(["accessors", 0, "count"], 16777217))
# out-of-range values in Lockstep's own extras
def lockstep_extras(field, value, where="state"):
    def f(g):
        # a file written by `lockstep export` carries extras.lockstep on every node; one value broken
        state = {"depthTest": True, "depthFunc": 1, "depthMask": True, "cull": 0, "frontFace": 0, "shadeModel": 0,
                 "lighting": False, "normalize": False, "rescaleNormal": False, "blend": False, "blendSrc": 1, "blendDst": 0,
                 "alphaTest": False, "alphaFunc": 7, "alphaRef": 0.0, "pointSize": 1.0, "lineWidth": 1.0,
                 "polygonFront": 0, "polygonBack": 0, "color": [1, 1, 1, 1]}
        mat = {"ambient": [0.2, 0.2, 0.2, 1], "diffuse": [0.8, 0.8, 0.8, 1], "specular": [0, 0, 0, 1], "emission": [0, 0, 0, 1], "shininess": 0}
        x = {"ops": [], "state": state, "submission": 4, "texEnv": 0, "front": mat, "separateBack": False, "back": mat}
        if where == "state":
            state[field] = value
        elif where == "ops":
            x["ops"] = value
        elif where == "front":
            mat = dict(mat)
            mat[field] = value
            x["front"] = mat
        g.doc["nodes"][0]["extras"] = {"lockstep": x}
    return f
gltf("gltf-extras-linewidth-0", lockstep_extras("lineWidth", 0))
gltf("gltf-extras-pointsize-1000", lockstep_extras("pointSize", 1000))
gltf("gltf-extras-alpharef-2", lockstep_extras("alphaRef", 2))
gltf("gltf-extras-frustum-zero", lockstep_extras(None, [[1, 0, 0, 0, 0, 0, 0]], "ops"))
gltf("gltf-extras-perspective-fovy-0", lockstep_extras(None, [[2, 0, 1, 1, 10]], "ops"))
gltf("gltf-extras-shininess-500", lockstep_extras("shininess", 500, "front"))
gltf("gltf-extras-float-overflow", lockstep_extras("pointSize", 1e300))
def spot_cutoff(g):
    g.doc["scenes"][0]["extras"] = {"lockstep": {
        "name": "s", "description": "d", "duration": 1, "root": 0, "sampleTimes": [0],
        "camera": {"fovy": 35, "zNear": 1, "zFar": 10, "eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0]},
        "lightModel": {"ambient": [0.2, 0.2, 0.2, 1], "localViewer": False, "twoSide": False}, "clearColor": [0, 0, 0, 1],
        "lights": [{"enabled": True, "ambient": [0, 0, 0, 1], "diffuse": [1, 1, 1, 1], "specular": [1, 1, 1, 1], "position": [0, 0, 1, 0],
                    "spotDirection": [0, 0, -1], "spotExponent": 0, "spotCutoff": -1, "constantAttenuation": 1,
                    "linearAttenuation": 0, "quadraticAttenuation": 0, "modelview": []}],
        "controls": []}}
gltf("gltf-extras-spot-cutoff-minus-1", spot_cutoff)
def camera_zero_fov(g):
    spot_cutoff(g)
    x = g.doc["scenes"][0]["extras"]["lockstep"]
    x["lights"][0]["spotCutoff"] = 180
    x["camera"]["fovy"] = 0
gltf("gltf-extras-camera-fovy-0", camera_zero_fov)
# other structural breaks
gltf("gltf-index-out-of-range", lambda g: (g.bin.__setitem__(slice(40, 42), u16(7)), None)[1])
gltf("gltf-accessor-past-view", set_(["accessors", 0, "count"], 4))
gltf("gltf-view-past-buffer", set_(["bufferViews", 0, "byteLength"], 400))
gltf("gltf-node-cycle", lambda g: (g.doc["nodes"].extend([{"children": [2]}, {"children": [1]}]), None)[1])
gltf("gltf-nan-position", lambda g: (g.bin.__setitem__(slice(12, 16), b"\0\0\xc0\x7f"), None)[1])
gltf("gltf-anim-times-decreasing", lambda g: (g.doc.__setitem__("animations", [anim(g, [0, 1, 0.5], [0] * 9)]), None)[1])
gltf("gltf-anim-output-short", lambda g: (g.doc.__setitem__("animations", [anim(g, [0, 1, 2], [0] * 6)]), None)[1])
gltf("gltf-uri-outside-folder", lambda g: (g.doc.__setitem__("buffers", [{"byteLength": 44, "uri": "../outside.bin"}]), None)[1])
gltf("gltf-not-json", lambda g: "this is not JSON at all {")
gltf("gltf-top-level-array", lambda g: "[1, 2, 3]")
gltf("gltf-empty", lambda g: "")
gltf("gltf-png-bytes", lambda g: PNG_1x1)
# accepted with a warning (exit 0): the feature is named on stderr
def skin_and_morph(g):
    g.doc["skins"] = [{"name": "rig", "joints": [0]}]
    g.doc["nodes"][0]["skin"] = 0
    t = g.add_accessor(f32(0, 0, 0, 0, 0, 0, 0, 0, 0), 5126, "VEC3", 3)
    g.doc["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": t}]
    g.doc["meshes"][0]["weights"] = [0.5]
    g.doc["animations"] = [anim(g, [0, 1], [0] * 6), anim(g, [0, 1], [0] * 6)]
    g.doc["animations"][1]["name"] = "second"
    g.doc["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
gltf("warn-gltf-skin-morph-animations-extension", skin_and_morph)
def unused_textures(g):
    with_texture(g, {"normalTexture": {"index": 0}, "occlusionTexture": {"index": 0}, "emissiveTexture": {"index": 0}})
    g.doc["materials"][0]["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {"index": 0}
    g.doc["meshes"][0]["primitives"][0]["attributes"]["TANGENT"] = g.add_accessor(f32(*([1, 0, 0, 1] * 3)), 5126, "VEC4", 3)
gltf("warn-gltf-unapplied-textures", unused_textures)

# ------------------------------------------------------------------ GLB
def glb(name, data):
    emit(name + ".glb", data)
good = Gltf().glb()
glb("glb-png-renamed", PNG_1x1)
glb("glb-json-renamed", Gltf().text())
glb("glb-truncated-header", good[:8])
glb("glb-length-past-file", good[:8] + struct.pack("<I", len(good) + 100) + good[12:])
glb("glb-version-1", good[:4] + struct.pack("<I", 1) + good[8:])
glb("glb-chunk0-not-json", good[:16] + b"BIN\0" + good[20:])
glb("glb-json-chunk-past-end", good[:12] + struct.pack("<I", 0xFFFFFFF0) + good[16:])
jlen = struct.unpack("<I", good[12:16])[0]
glb("glb-chunk1-not-bin", good[:20 + jlen + 4] + b"XXXX" + good[20 + jlen + 8:])
glb("glb-bin-chunk-past-end", good[:20 + jlen] + struct.pack("<I", 0x7FFFFFFF) + good[20 + jlen + 4:])
g = Gltf()
g.doc["buffers"] = [{"byteLength": 4096}]
glb("glb-buffer-longer-than-bin", g.glb())
g = Gltf()
glb("glb-json-nan", good.replace(b'"count": 3, ', b'"count":NaN,', 1))
glb("glb-deep-json", good[:20] + (b"[" * 300).ljust(jlen, b" ") + good[20 + jlen:])

# ------------------------------------------------------------------ 3DS
def ch(cid, *payload):
    p = b"".join(payload)
    return struct.pack("<HI", cid, 6 + len(p)) + p


def tri_mesh(verts=None, faces=None, uv=None, extra=b""):
    verts = verts if verts is not None else [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    faces = faces if faces is not None else [(0, 1, 2)]
    vl = ch(0x4110, struct.pack("<H", len(verts)), b"".join(struct.pack("<3f", *v) for v in verts))
    fl = ch(0x4120, struct.pack("<H", len(faces)), b"".join(struct.pack("<4H", a, b, c, 7) for a, b, c in faces),
            ch(0x4130, b"mat\0", struct.pack("<H", len(faces)), b"".join(struct.pack("<H", i) for i in range(len(faces)))))
    return ch(0x4100, vl, fl, uv or b"", extra)


def material():
    return ch(0xAFFF, ch(0xA000, b"mat\0"), ch(0xA020, ch(0x0011, b"\xc0\x80\x40")))


def kf_node(name, parent, node_id=None, cid=0xB002, tracks=b""):
    parts = []
    if node_id is not None:
        parts.append(ch(0xB030, struct.pack("<H", node_id)))
    parts.append(ch(0xB010, name + b"\0", struct.pack("<HHH", 0, 0, parent)))
    parts.append(tracks)
    return ch(cid, *parts)


def pos_track(keys, flags=0, extra=b""):
    body = struct.pack("<H8sI", 0, b"\0" * 8, len(keys))
    for frame, v in keys:
        body += struct.pack("<IH", frame, flags) + extra + struct.pack("<3f", *v)
    return ch(0xB020, body)


def file3ds(mesh=None, kf=b"", editor_extra=b"", top_extra=b""):
    mesh = mesh if mesh is not None else tri_mesh()
    ed = ch(0x3D3D, ch(0x3D3E, struct.pack("<I", 3)), material(), ch(0x4000, b"tri\0", mesh), editor_extra)
    return ch(0x4D4D, ch(0x0002, struct.pack("<I", 3)), ed, kf, top_extra)


emit("valid-3ds.3ds", file3ds())
emit("3ds-face-index-past-vertices.3ds", file3ds(tri_mesh(faces=[(0, 1, 5)])))
emit("3ds-faces-without-vertices.3ds", file3ds(ch(0x4100, ch(0x4120, struct.pack("<H", 1), struct.pack("<4H", 0, 1, 2, 0)))))
kf = ch(0xB000, kf_node(b"tri", 1, 0), kf_node(b"tri2", 0, 1))
emit("3ds-keyframer-parent-cycle.3ds", file3ds(kf=kf))
emit("3ds-keyframer-self-parent.3ds", file3ds(kf=ch(0xB000, kf_node(b"tri", 0, 0))))
def bad_len(cid, payload):
    return struct.pack("<HI", cid, 6 + len(payload)) + payload
vl_short = struct.pack("<HI", 0x4110, 6 + 2 + 24) + struct.pack("<H", 3) + struct.pack("<6f", 0, 0, 0, 1, 0, 0)
emit("3ds-vertex-list-wrong-length.3ds", file3ds(ch(0x4100, vl_short, ch(0x4120, struct.pack("<H", 1), struct.pack("<4H", 0, 1, 2, 0)))))
emit("3ds-face-list-too-short.3ds", file3ds(ch(0x4100, ch(0x4110, struct.pack("<H", 3), struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)),
                                               ch(0x4120, struct.pack("<H", 4), struct.pack("<4H", 0, 1, 2, 0)))))
emit("3ds-uv-list-wrong-length.3ds", file3ds(tri_mesh(uv=ch(0x4140, struct.pack("<H", 3), struct.pack("<4f", 0, 0, 1, 0)))))
emit("3ds-local-axes-wrong-length.3ds", file3ds(tri_mesh(extra=ch(0x4160, struct.pack("<6f", 1, 0, 0, 0, 1, 0)))))
def mat_bad_colour():
    return ch(0xAFFF, ch(0xA000, b"mat\0"), ch(0xA020, ch(0x0011, b"\xc0\x80")))
emit("3ds-colour-chunk-wrong-length.3ds", ch(0x4D4D, ch(0x3D3D, mat_bad_colour(), ch(0x4000, b"tri\0", tri_mesh()))))
emit("3ds-percent-chunk-wrong-length.3ds", ch(0x4D4D, ch(0x3D3D, ch(0xAFFF, ch(0xA000, b"mat\0"), ch(0xA040, ch(0x0030, b"\x10"))), ch(0x4000, b"tri\0", tri_mesh()))))
emit("3ds-node-id-wrong-length.3ds", file3ds(kf=ch(0xB000, ch(0xB002, ch(0xB030, b"\x00\x00\x00"), ch(0xB010, b"tri\0", struct.pack("<HHH", 0, 0, 0xFFFF))))))
emit("3ds-camera-too-short.3ds", file3ds(editor_extra=ch(0x4000, b"cam\0", ch(0x4700, struct.pack("<6f", 0, 0, 5, 0, 0, 0)))))
emit("3ds-track-key-count-too-big.3ds", file3ds(kf=ch(0xB000, kf_node(b"tri", 0xFFFF, 0, tracks=ch(0xB020, struct.pack("<H8sI", 0, b"\0" * 8, 1000))))))
emit("3ds-not-3ds.3ds", b"PK\x03\x04 this is a zip file")
emit("3ds-too-short.3ds", b"MM\x10")
emit("3ds-chunk-length-past-file.3ds", file3ds()[:40])
emit("3ds-png-bytes.3ds", PNG_1x1)
emit("3ds-smoothing-wrong-length.3ds", file3ds(ch(0x4100, ch(0x4110, struct.pack("<H", 3), struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)),
                                                   ch(0x4120, struct.pack("<H", 1), struct.pack("<4H", 0, 1, 2, 0), ch(0x4150, b"\1\0")))))
# accepted with warnings: a light, fog, and a track with spline parameters
lights = ch(0x4000, b"lamp\0", ch(0x4600, struct.pack("<3f", 0, 0, 10))) + ch(0x2200, struct.pack("<4f", 0, 0, 100, 100))
spline = ch(0xB000, kf_node(b"tri", 0xFFFF, 0, tracks=pos_track([(0, (0, 0, 0)), (30, (1, 0, 0))], flags=1, extra=struct.pack("<f", 0.5))),
            kf_node(b"lamp", 0xFFFF, 1, cid=0xB005))
emit("warn-3ds-light-fog-spline.3ds", file3ds(kf=spline, editor_extra=lights))

# ------------------------------------------------------------------ not regular files
def special(name, kind, cmd="render"):
    p = os.path.join(out, name)
    if kind == "fifo":
        os.mkfifo(p)
    elif kind == "dir":
        os.mkdir(p)
    elif kind == "loop":
        os.symlink(name, p)
    elif kind == "dangling":
        os.symlink("nothere-" + name, p)
    manifest.append((name.replace(".", "-"), cmd, name))


special("fifo-model.gltf", "fifo")
special("fifo-model.glb", "fifo")
special("fifo-model.3ds", "fifo")
special("dir-model.glb", "dir")
special("dir-model.3ds", "dir")
special("symlink-loop.gltf", "loop")
special("symlink-loop.3ds", "loop")
special("dangling-link.gltf", "dangling")
special("missing-file.gltf", "none")
special("missing-file.3ds", "none")
special("fifo-case.json", "fifo", "lint")
special("symlink-loop-case.json", "loop", "lint")
os.mkdir(os.path.join(out, "case-folder-with-loop"))
os.symlink("a.json", os.path.join(out, "case-folder-with-loop", "a.json"))
manifest.append(("case-folder-with-loop", "lint", "case-folder-with-loop"))

# ------------------------------------------------------------------ case JSON
base_case = {"name": "malformed/x", "nodes": [{"mesh": {"builtin": "box"}}]}


def case(name, text_or_mutate):
    if callable(text_or_mutate):
        c = copy.deepcopy(base_case)
        r = text_or_mutate(c)
        text = r if isinstance(r, str) else json.dumps(c)
    else:
        text = text_or_mutate
    emit(name + ".json", text, "lint")


case("case-number-overflow", '{"name": "malformed/x", "time": 1e999, "nodes": []}')
case("case-deep-nesting", '{"name": "malformed/x", "nodes": ' + "[" * 20000 + "]" * 20000 + "}")
case("case-float-overflow", lambda c: c.__setitem__("time", 1e300))
case("case-frustum-all-zero", lambda c: c.__setitem__("projection", [["glFrustum", 0, 0, 0, 0, 0, 0]]))
case("case-ortho-near-equals-far", lambda c: c.__setitem__("projection", [["glOrtho", -1, 1, -1, 1, 1, 1]]))
case("case-perspective-fovy-0", lambda c: c.__setitem__("projection", [["gluPerspective", 0, 1, 1, 10]]))
case("case-lookat-eye-is-center", lambda c: c.__setitem__("view", [["gluLookAt", 1, 2, 3, 1, 2, 3, 0, 1, 0]]))
case("case-linewidth-0", lambda c: c["nodes"][0].__setitem__("state", {"lineWidth": 0}))
case("case-spot-cutoff-minus-1", lambda c: c.__setitem__("lights", [{"spotCutoff": -1}]))
case("case-probe-outside", lambda c: c.__setitem__("probes", [{"pixel": [64, 0], "rgba": [0, 0, 0, 255]}]))
case("case-unknown-key", lambda c: c.__setitem__("colour", [1, 0, 0]))
case("case-name-number", lambda c: c.__setitem__("name", 5))
case("case-not-json", "{ this is not json")
case("case-trailing-garbage", json.dumps(base_case) + " }")
case("case-top-level-array", "[]")
case("case-size-float", lambda c: c.__setitem__("size", [32.5, 32]))
case("case-inline-index-past-vertices", lambda c: c["nodes"].__setitem__(0, {"mesh": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 3]}}))

# ------------------------------------------------------------------ fuzzer finds (tests/fuzz/crashes)
crashes = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fuzz", "crashes")
for fn in sorted(os.listdir(crashes)) if os.path.isdir(crashes) else []:
    if fn.endswith(".md"):
        continue
    data = open(os.path.join(crashes, fn), "rb").read()
    kind = fn.split("-", 1)[0]
    if kind == "case":
        emit("fuzz-" + fn + ".json", data, "lint")
    elif kind == "3ds":
        emit("fuzz-" + fn + ".3ds", data)
    else:
        emit("fuzz-" + fn + (".glb" if data[:4] == b"glTF" else ".gltf"), data)

with open(os.path.join(out, "manifest.tsv"), "w") as f:
    for name, cmd, file in manifest:
        f.write("%s\t%s\t%s\n" % (name, cmd, file))
print("%d inputs in %s" % (len(manifest), out))
