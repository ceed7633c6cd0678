# SPDX-License-Identifier: Apache-2.0
"""The sorting cell of the paper's section 5 in simulation.

Every part of a scene is picked at its centroid and turned about it by the rotation that brings it to the
target pose (eq. 7 generalised to 360 degrees with the LIRS direction). A part's pose is its direction
relative to the direction of the same part at pose 0 (its template; recognition is taken from the scene,
as the cell would get it from template matching). The template is also the reference shape of the part
(lirs.measure.flag_mismatch), and only a full answer (lirs.measure.full_answer) is acted on: any other part
is left where it lies, with the reason. The result is checked by rendering each part at its new pose and
measuring it again.
"""

from dataclasses import replace

from .angles import angle_diff, wrap360
from .errors import LirsError
from .measure import flag_mismatch, full_answer, reference_object
from .scene import render
from .sweep import main_object


def _alone(scene, placement):
    return replace(scene, parts=[placement])


def _match(obj, truth_parts):
    """Index of the scene part whose true centroid lies in the object's bbox, nearest its centroid."""
    x0, y0, x1, y1 = obj["bbox"]
    cx, cy = obj["centroid"] if obj["centroid"] else ((x0 + x1) / 2, (y0 + y1) / 2)
    inside = [(abs(p["centroid_px"][0] - cx) + abs(p["centroid_px"][1] - cy), i) for i, p in enumerate(truth_parts)
              if x0 - 0.5 <= p["centroid_px"][0] <= x1 + 0.5 and y0 - 0.5 <= p["centroid_px"][1] <= y1 + 0.5]
    return min(inside)[1] if inside else None


def sort_scene(scene, target_deg, measure):
    """Per measured object: pick point, pose, rotation to apply and the check after the move.

    measure(gray) -> objects. Returns (rows, image, objects); a row's `placed` says whether the cell
    turned the part, and `reason` why not.
    """
    gray, truth = render(scene)
    objects = measure(gray)
    rows = []
    for obj in objects:
        row = dict(bbox=obj["bbox"], pick=obj["centroid"], status=obj["status"], part=None, shape=None,
                   pose=None, rotation=None, after=None, residual=None, true_residual=None, placed=False,
                   reason=None)
        rows.append(row)
        i = _match(obj, truth["parts"])
        if i is None:
            obj["status"].append("unmatched")
            row["reason"] = "matches no part of the scene"
            continue
        part = scene.parts[i]
        row["part"], row["shape"] = i, part.shape
        if full_answer(obj):
            try:
                template = reference_object(measure(render(_alone(scene, replace(part, angle_deg=0.0)))[0]))
            except LirsError:
                row["reason"] = "its template has no measurable direction"
                continue
            flag_mismatch([obj], template)
        if not full_answer(obj):
            row["reason"] = "not a full answer: " + (" ".join(obj["status"]) or "no rotation")
            continue
        pose = wrap360(obj["direction_deg"] - template["direction_deg"])
        rotation = wrap360(target_deg - pose)
        moved = replace(part, angle_deg=part.angle_deg + rotation)
        row.update(pose=pose, rotation=rotation, placed=True,
                   true_residual=angle_diff(moved.angle_deg, target_deg))
        after = main_object(measure(render(_alone(scene, moved))[0]))
        if after is not None and full_answer(after):
            row["after"] = wrap360(after["direction_deg"] - template["direction_deg"])
            row["residual"] = angle_diff(row["after"], target_deg)
    return rows, gray, objects
