# Mesh files made by another tool, for the parser tests (tests/unit/foreign-meshes.test.ts,
# tests/wasm/foreign-meshes-import.test.ts): Blender's own primitives exported by Blender's own
# OBJ, STL (ASCII and binary) and glTF (.glb, .gltf) exporters, with their defaults where a
# user would keep them, into tests/fixtures/blender/, and manifest.json beside them: what
# Blender says of each file's mesh (triangles, bounding box in the file's axes and units,
# area, volume, closed or not), so that the tests compare our readers with Blender's numbers
# and not with our own writer's.
#
# Run (Blender 3.4, Debian's `blender` package; nothing of it is needed at test time):
#   blender -b --factory-startup -P scripts/make-foreign-meshes.py
#
# The files are committed; run this again only to change them (a run may reorder the UV
# sphere's normals, Blender's exporters being multithreaded: the geometry is the same).

# Blender 3.4's glTF exporter still uses numpy.bool, which numpy 1.24 removed.
import numpy

numpy.bool = bool

import json
import math
import os

import bmesh
import bpy

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "fixtures", "blender")


def clear_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for mesh in list(bpy.data.meshes):
        bpy.data.meshes.remove(mesh)


def plane():
    """Blender's plane: 6 cm square, flat (normal +Z in Blender), turned 30° about Z."""
    bpy.ops.mesh.primitive_plane_add(
        size=0.06, location=(0.2, 0.1, 1.5), rotation=(0, 0, math.radians(30))
    )
    return bpy.context.active_object


def cube():
    """Blender's cube: 10 cm, turned 45° about Z, off the origin."""
    bpy.ops.mesh.primitive_cube_add(
        size=0.1, location=(-0.3, 0.4, 0.05), rotation=(0, 0, math.radians(45))
    )
    return bpy.context.active_object


def uv_sphere():
    """Blender's UV sphere: 4 cm radius, 12 segments, 6 rings (quads, triangles at the poles)."""
    bpy.ops.mesh.primitive_uv_sphere_add(
        segments=12, ring_count=6, radius=0.04, location=(0, 0, 1)
    )
    return bpy.context.active_object


def twisted_plate():
    """A 12 × 3 cm plane subdivided 8 × 8 and twisted 90° about its long axis (Simple Deform)."""
    bpy.ops.mesh.primitive_plane_add(size=1, location=(0, 0, 2))
    obj = bpy.context.active_object
    obj.scale = (0.12, 0.03, 1)
    bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    bpy.ops.mesh.subdivide(number_cuts=7)
    bpy.ops.object.mode_set(mode="OBJECT")
    twist = obj.modifiers.new("twist", "SIMPLE_DEFORM")
    twist.deform_method = "TWIST"
    twist.deform_axis = "X"
    twist.angle = math.radians(90)
    bpy.ops.object.modifier_apply(modifier=twist.name)
    return obj


def y_up(p):
    """Blender's Z-up world to the Y-up files (OBJ's default forward -Z up Y, glTF's +Y up)."""
    return (p[0], p[2], -p[1])


def z_up(p):
    return (p[0], p[1], p[2])


def describe(obj):
    """Blender's numbers of the object's world-space mesh, triangulated as Blender's STL and
    glTF exporters do (its loop triangles): triangles, closed or not, area, volume, points."""
    data = obj.data
    data.calc_loop_triangles()
    world = obj.matrix_world
    points = [tuple(world @ v.co) for v in data.vertices]
    area = 0.0
    volume = 0.0
    for tri in data.loop_triangles:
        a, b, c = (world @ data.vertices[i].co for i in tri.vertices)
        area += (b - a).cross(c - a).length / 2
        volume += a.dot(b.cross(c)) / 6
    mesh = bmesh.new()
    mesh.from_mesh(data)
    closed = all(edge.is_manifold for edge in mesh.edges)
    mesh.free()
    return len(data.loop_triangles), closed, area, abs(volume) if closed else 0.0, points


def box(points, axes, scale):
    mapped = [axes(p) for p in points]
    low = [min(p[i] for p in mapped) * scale for i in range(3)]
    high = [max(p[i] for p in mapped) * scale for i in range(3)]
    return [round(x, 7) for x in low], [round(x, 7) for x in high]


def select_only(obj):
    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj


def export(obj, shape, name, kind, scale=1.0):
    """One file of `obj`: kind obj | stl-ascii | stl-binary | glb | gltf; returns its entry."""
    select_only(obj)
    ext = {"obj": "obj", "stl-ascii": "stl", "stl-binary": "stl", "glb": "glb", "gltf": "gltf"}
    path = os.path.join(OUT, f"{name}.{ext[kind]}")
    if kind == "obj":
        bpy.ops.wm.obj_export(
            filepath=path, export_selected_objects=True, export_materials=False, global_scale=scale
        )
        axes = y_up
    elif kind.startswith("stl"):
        bpy.ops.export_mesh.stl(
            filepath=path, use_selection=True, ascii=kind == "stl-ascii", global_scale=scale
        )
        axes = z_up
    else:
        assert scale == 1.0, "glTF is in metres"
        bpy.ops.export_scene.gltf(
            filepath=path,
            export_format="GLB" if kind == "glb" else "GLTF_EMBEDDED",
            use_selection=True,
            export_apply=True,
        )
        axes = y_up
    triangles, closed, area, volume, points = describe(obj)
    low, high = box(points, axes, scale)
    return {
        "file": os.path.basename(path),
        "format": kind,
        "shape": shape,
        "up_axis": "z" if axes is z_up else "y",
        "units_per_metre": scale,
        "triangles": triangles,
        "closed": closed,
        "min": low,
        "max": high,
        "area_m2": round(area, 10),
        "volume_m3": round(volume, 12),
        "bytes": os.path.getsize(path),
    }


def main():
    os.makedirs(OUT, exist_ok=True)
    entries = []
    for name, make in (
        ("plane", plane),
        ("cube", cube),
        ("uv-sphere", uv_sphere),
        ("twisted-plate", twisted_plate),
    ):
        clear_scene()
        obj = make()
        entries.append(export(obj, name, name, "obj"))
        entries.append(export(obj, name, f"{name}-ascii", "stl-ascii"))
        entries.append(export(obj, name, f"{name}-binary", "stl-binary"))
        entries.append(export(obj, name, name, "glb"))
        entries.append(export(obj, name, name, "gltf"))
        if make is twisted_plate:
            # The same plate in millimetres, as CAD tools and 3D printers write them.
            entries.append(export(obj, name, f"{name}-mm", "obj", 1000.0))
            entries.append(export(obj, name, f"{name}-mm", "stl-binary", 1000.0))
    manifest = {
        "generator": f"Blender {bpy.app.version_string}, scripts/make-foreign-meshes.py",
        "note": "min/max: the box in the file's own axes and units (Blender's Z-up world "
        "turned as each exporter turns it); area and volume in metres, of Blender's mesh",
        "files": entries,
    }
    with open(os.path.join(OUT, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=2)
        f.write("\n")
    print(f"wrote {len(entries)} files and manifest.json to {os.path.normpath(OUT)}")


main()
