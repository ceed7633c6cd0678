"""The sorting cell of the paper's section 5 in simulation.

Every part of a scene is picked at its centroid and turned about it by the rotation that brings it to the
target pose (eq. 7 generalised to 360 degrees with the LIRS direction). A part's pose is its direction
relative to the direction of the same part at pose 0 (its template; recognition is taken from the scene,
as the cell would get it from template matching). The result is checked by rendering each part at its new
pose and measuring it again.
"""

from dataclasses import replace

from .angles import angle_diff, wrap180, wrap360
from .scene import render
from .sweep import main_object


def _alone(scene, placement):
    return replace(scene, parts=[placement])


def _pose(obj, template):
    """(pose angle, period) of a measured part against its template, or (None, None)."""
    if obj is None or obj["direction_deg"] is None or template is None or template["direction_deg"] is None:
        return None, None
    if "centrosymmetric" in obj["status"]:
        return wrap180(obj["direction_deg"] - template["direction_deg"]), 180.0
    return wrap360(obj["direction_deg"] - template["direction_deg"]), 360.0


def _match(obj, truth_parts):
    """Index of the scene part whose true centroid lies in the object's bbox, nearest its centroid."""
    x0, y0, x1, y1 = obj["bbox"]
    cx, cy = obj["centroid"] if obj["centroid"] else ((x0 + x1) / 2, (y0 + y1) / 2)
    inside = [(abs(p["centroid_px"][0] - cx) + abs(p["centroid_px"][1] - cy), i) for i, p in enumerate(truth_parts)
              if x0 - 0.5 <= p["centroid_px"][0] <= x1 + 0.5 and y0 - 0.5 <= p["centroid_px"][1] <= y1 + 0.5]
    return min(inside)[1] if inside else None


def sort_scene(scene, target_deg, measure):
    """Per measured object: pick point, pose, rotation to apply and the check after the move.

    measure(gray) -> objects. Returns (rows, image).
    """
    gray, truth = render(scene)
    rows = []
    for obj in measure(gray):
        row = dict(bbox=obj["bbox"], pick=obj["centroid"], status=list(obj["status"]), part=None, shape=None,
                   pose=None, rotation=None, after=None, residual=None, true_residual=None)
        rows.append(row)
        i = _match(obj, truth["parts"])
        if i is None:
            row["status"].append("unmatched")
            continue
        part = scene.parts[i]
        row["part"], row["shape"] = i, part.shape
        template = main_object(measure(render(_alone(scene, replace(part, angle_deg=0.0)))[0]))
        pose, period = _pose(obj, template)
        if pose is None:
            continue
        rotation = wrap360(target_deg - pose) if period == 360.0 else wrap180(target_deg - pose)
        moved = replace(part, angle_deg=part.angle_deg + rotation)
        after, _ = _pose(main_object(measure(render(_alone(scene, moved))[0])), template)
        row.update(pose=pose, rotation=rotation, period=period,
                   true_residual=angle_diff(moved.angle_deg, target_deg, period))
        if after is not None:
            row.update(after=after, residual=angle_diff(after, target_deg, period))
    return rows, gray

