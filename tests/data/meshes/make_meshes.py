#!/usr/bin/env python3
"""Writes the test meshes of tests/cell: one box, 0.4 x 0.3 x 0.2 m from (0.1, 0.2, 0.3) m in the cell
frame (z up), in several formats, units and up axes. Rerun to regenerate; the outputs are committed. (broken_zip.3mf
is not made here: tests/fuzz made it from box_mm.3mf, a zip entry that fails its checksum; nor is
count_bomb.dae, which tests/fuzz made from box_m_yup.dae: two bytes changed, and assimp allocates
without bound on it.)"""
import base64, struct, zipfile

LO = (0.1, 0.2, 0.3)
SIZE = (0.4, 0.3, 0.2)
V = [(LO[0] + SIZE[0] * (i & 1), LO[1] + SIZE[1] * ((i >> 1) & 1), LO[2] + SIZE[2] * ((i >> 2) & 1)) for i in range(8)]
QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
T = [t for q in QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]

def scaled(s, yup=False):
    out = []
    for x, y, z in V:
        p = (x / s, y / s, z / s)
        out.append((p[0], p[2], -p[1]) if yup else p)  # z up -> y up: (x, y, z) -> (x, z, -y)
    return out

def stl_binary(name, vs):
    with open(name, "wb") as f:
        f.write(b"wearplace test box".ljust(80, b" "))
        f.write(struct.pack("<I", len(T)))
        for t in T:
            f.write(struct.pack("<3f", 0, 0, 0))
            for i in t:
                f.write(struct.pack("<3f", *vs[i]))
            f.write(b"\0\0")

def stl_ascii(name, vs):
    with open(name, "w") as f:
        f.write("solid box\n")
        for t in T:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for i in t:
                f.write("   vertex %.9g %.9g %.9g\n" % vs[i])
            f.write("  endloop\n endfacet\n")
        f.write("endsolid box\n")

def obj(name, vs):
    with open(name, "w") as f:
        for v in vs:
            f.write("v %.9g %.9g %.9g\n" % v)
        for t in T:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))

def dae(name, vs, unit_m, unit_name, up):
    pos = " ".join("%.9g %.9g %.9g" % v for v in vs)
    idx = " ".join("%d" % i for t in T for i in t)
    with open(name, "w") as f:
        f.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="{unit_name}" meter="{unit_m}"/><up_axis>{up}</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box"><mesh>
      <source id="box-pos"><float_array id="box-pos-array" count="{3 * len(vs)}">{pos}</float_array>
        <technique_common><accessor source="#box-pos-array" count="{len(vs)}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
      <triangles count="{len(T)}"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>{idx}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n" name="n">
    <instance_geometry url="#box"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")

def gltf(name, vs):
    data = b"".join(struct.pack("<3f", *v) for v in vs) + b"".join(struct.pack("<3H", *t) for t in T)
    nv = 12 * len(vs)
    lo = [min(v[k] for v in vs) for k in range(3)]
    hi = [max(v[k] for v in vs) for k in range(3)]
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    with open(name, "w") as f:
        f.write('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],'
                '"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],'
                f'"buffers":[{{"byteLength":{len(data)},"uri":"{uri}"}}],'
                f'"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{nv}}},'
                f'{{"buffer":0,"byteOffset":{nv},"byteLength":{len(data) - nv}}}],'
                f'"accessors":[{{"bufferView":0,"componentType":5126,"count":{len(vs)},"type":"VEC3","min":{lo},"max":{hi}}},'
                f'{{"bufferView":1,"componentType":5123,"count":{3 * len(T)},"type":"SCALAR"}}]}}')

def three_mf(name, vs):
    verts = "".join('<vertex x="%.9g" y="%.9g" z="%.9g"/>' % v for v in vs)
    tris = "".join('<triangle v1="%d" v2="%d" v3="%d"/>' % t for t in T)
    model = ('<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" xml:lang="en-US" '
             'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources>'
             f'<object id="1" type="model"><mesh><vertices>{verts}</vertices><triangles>{tris}</triangles></mesh></object>'
             '</resources><build><item objectid="1"/></build></model>')
    rels = ('<?xml version="1.0" encoding="UTF-8"?>\n<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
            '<Relationship Target="/3D/3dmodel.model" Id="rel0" '
            'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>')
    types = ('<?xml version="1.0" encoding="UTF-8"?>\n<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
             '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
             '<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>')
    with zipfile.ZipFile(name, "w", zipfile.ZIP_DEFLATED) as z:
        for n, text in (("[Content_Types].xml", types), ("_rels/.rels", rels), ("3D/3dmodel.model", model)):
            info = zipfile.ZipInfo(n, date_time=(2026, 1, 1, 0, 0, 0))
            z.writestr(info, text)

def ply_ascii_quads(name, vs):
    # the box's faces as quads, as CAD exporters write PLY: the loader triangulates them
    with open(name, "w") as f:
        f.write("ply\nformat ascii 1.0\ncomment wearplace test box\n")
        f.write(f"element vertex {len(vs)}\nproperty float x\nproperty float y\nproperty float z\n")
        f.write(f"element face {len(QUADS)}\nproperty list uchar int vertex_indices\nend_header\n")
        for v in vs:
            f.write("%.9g %.9g %.9g\n" % v)
        for q in QUADS:
            f.write("4 %d %d %d %d\n" % q)

def ply_binary(name, vs):
    with open(name, "wb") as f:
        f.write(b"ply\nformat binary_little_endian 1.0\n")
        f.write(f"element vertex {len(vs)}\nproperty float x\nproperty float y\nproperty float z\n".encode())
        f.write(f"element face {len(T)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
        for v in vs:
            f.write(struct.pack("<3f", *v))
        for t in T:
            f.write(struct.pack("<B3i", 3, *t))

stl_binary("box_mm.stl", scaled(0.001))
stl_ascii("box_mm_ascii.stl", scaled(0.001))
obj("box_m.obj", scaled(1.0))
dae("box_in_zup.dae", scaled(0.0254), 0.0254, "inch", "Z_UP")
dae("box_m_yup.dae", scaled(1.0, yup=True), 1, "meter", "Y_UP")
gltf("box.gltf", scaled(1.0, yup=True))
three_mf("box_mm.3mf", scaled(0.001))
ply_ascii_quads("box_mm_quads.ply", scaled(0.001))
ply_binary("box_m.ply", scaled(1.0))
