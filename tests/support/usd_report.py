"""What Pixar's USD (usd-core) reads from a scene's .usda or .usdz, against the scene's result
JSON, for tests/wasm/cli-usd.test.ts: the stage's metadata, and per object its prim, its
prototype, its visibility before and at its release, and the largest differences between its
transform and the JSON's frames. Prints one JSON object.

usage: python usd_report.py STAGE.usd[a|z] RESULT.json [--package]
"""
import json
import sys

from pxr import Gf, Sdf, Usd, UsdGeom, UsdValidation


def key_frames(frames):
    """The frames that are samples (finite), as the writer keeps them: a frame at the same time
    code as the one before replaces it."""
    out = []
    for f in frames:
        values = [f["t"], *f["position"], *f["orientation"]]
        if not all(isinstance(v, (int, float)) for v in values):
            continue
        out.append(f)
    return out


def report(stage_path, result_path, package):
    result = json.load(open(result_path))
    fps = result["fps"]
    stage = Usd.Stage.Open(stage_path)
    out = {
        "timeCodesPerSecond": stage.GetTimeCodesPerSecond(),
        "framesPerSecond": stage.GetFramesPerSecond(),
        "startTimeCode": stage.GetStartTimeCode(),
        "endTimeCode": stage.GetEndTimeCode(),
        "metersPerUnit": UsdGeom.GetStageMetersPerUnit(stage),
        "upAxis": str(UsdGeom.GetStageUpAxis(stage)),
        "defaultPrim": str(stage.GetDefaultPrim().GetPath()),
        "prototypes": [str(p.GetPath()) for p in stage.GetPrimAtPath("/Scene/Prototypes").GetChildren()],
        "prototypeMeshes": [],
        "objects": [],
        "set": stage.GetPrimAtPath("/Scene/Set").IsValid(),
    }
    if out["set"]:
        set_mesh = UsdGeom.Mesh(stage.GetPrimAtPath("/Scene/Set"))
        out["setMesh"] = {
            "points": len(set_mesh.GetPointsAttr().Get()),
            "faces": len(set_mesh.GetFaceVertexCountsAttr().Get()),
            "extent": [[round(v, 6) for v in e] for e in set_mesh.GetExtentAttr().Get()],
        }
    for proto in stage.GetPrimAtPath("/Scene/Prototypes").GetChildren():
        mesh = UsdGeom.Mesh(proto.GetChild("mesh"))
        out["prototypeMeshes"].append(
            {
                "points": len(mesh.GetPointsAttr().Get()),
                "faces": len(mesh.GetFaceVertexCountsAttr().Get()),
            }
        )
    objects = stage.GetPrimAtPath("/Scene/Objects").GetChildren()
    out["primCount"] = len(objects)
    for i, entry in enumerate(result["objects"]):
        index = entry.get("index", i)
        path = "/Scene/Objects/obj_%04d" % (index + 1)
        prim = stage.GetPrimAtPath(path)
        o = {"path": path, "valid": prim.IsValid()}
        out["objects"].append(o)
        if not prim.IsValid():
            continue
        xform = UsdGeom.Xform(prim)
        refs = []
        for spec in prim.GetPrimStack():
            for ref in spec.referenceList.GetAddedOrExplicitItems():
                refs.append(str(ref.primPath))
        o["references"] = refs
        o["instance"] = prim.IsInstance()
        o["typeName"] = str(prim.GetTypeName())
        o["opOrder"] = [op.GetOpName() for op in xform.GetOrderedXformOps()]
        start = entry["sim"]["start"]
        frames = key_frames(entry["frames"])
        release = start * fps
        o["release"] = release
        vis = xform.GetVisibilityAttr()
        o["visibleAtRelease"] = str(vis.Get(Usd.TimeCode(release)))
        o["visibleBefore"] = str(vis.Get(Usd.TimeCode(release / 2))) if release > 0 else None
        o["visibleAtStart"] = str(vis.Get(Usd.TimeCode(0)))
        o["visibleAtEnd"] = str(vis.Get(Usd.TimeCode(stage.GetEndTimeCode())))
        translate = prim.GetAttribute("xformOp:translate")
        orient = prim.GetAttribute("xformOp:orient")
        scale = prim.GetAttribute("xformOp:scale")
        o["orientType"] = str(orient.GetTypeName())
        o["translateSamples"] = translate.GetNumTimeSamples()
        o["scaleTimeSampled"] = scale.GetNumTimeSamples() > 0
        o["frames"] = len(frames)
        position_error = 0.0
        orientation_error = 0.0
        scale_error = 0.0
        matrix_error = 0.0
        size = entry["body"]["meshScale"]
        for f in frames:
            code = Usd.TimeCode((start + f["t"]) * fps)
            p = translate.Get(code)
            q = orient.Get(code)
            s = scale.Get(code)
            position_error = max(position_error, *(abs(p[a] - f["position"][a]) for a in range(3)))
            x, y, z, w = f["orientation"]
            im = q.GetImaginary()
            orientation_error = max(
                orientation_error,
                abs(q.GetReal() - w), abs(im[0] - x), abs(im[1] - y), abs(im[2] - z),
            )
            scale_error = max(scale_error, *(abs(s[a] - size) for a in range(3)))
            # The composed local transform moves the body's origin to the position and its x
            # axis to the rotated x axis (times the size).
            m = xform.GetLocalTransformation(code)
            origin = m.Transform(Gf.Vec3d(0, 0, 0))
            matrix_error = max(matrix_error, *(abs(origin[a] - f["position"][a]) for a in range(3)))
            axis = m.TransformDir(Gf.Vec3d(1, 0, 0))
            r = Gf.Rotation(Gf.Quatd(w, x, y, z)).TransformDir(Gf.Vec3d(size, 0, 0))
            matrix_error = max(matrix_error, *(abs(axis[a] - r[a]) for a in range(3)))
        o["positionError"] = position_error
        o["orientationError"] = orientation_error
        o["scaleError"] = scale_error
        o["matrixError"] = matrix_error
        # After the last frame the object stays where it landed.
        last = frames[-1]
        held = translate.Get(Usd.TimeCode(stage.GetEndTimeCode() + 10))
        o["heldError"] = max(abs(held[a] - last["position"][a]) for a in range(3))
    # Every validator usd-core has (the .usdz's packaging among them: stored, 64-byte aligned).
    registry = UsdValidation.ValidationRegistry()
    context = UsdValidation.ValidationContext(registry.GetOrLoadAllValidators())
    out["validationErrors"] = [
        "%s: %s" % (e.GetName(), e.GetMessage())
        for e in context.Validate(stage)
        if e.GetType() == UsdValidation.ValidationErrorType.Error
    ]
    if package:
        package_file = Sdf.ZipFile.Open(stage_path)
        out["packageFiles"] = []
        for name in package_file.GetFileNames():
            info = package_file.GetFileInfo(name)
            out["packageFiles"].append(
                {
                    "name": name,
                    "dataOffset": info.dataOffset,
                    "size": info.size,
                    "uncompressedSize": info.uncompressedSize,
                    "compressionMethod": info.compressionMethod,
                    "encrypted": info.encrypted,
                }
            )
    layer = stage.GetRootLayer()
    out["subLayers"] = list(layer.subLayerPaths)
    out["customLayerData"] = dict(layer.customLayerData)
    return out


if __name__ == "__main__":
    print(json.dumps(report(sys.argv[1], sys.argv[2], "--package" in sys.argv[3:])))
