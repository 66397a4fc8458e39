"""A user's own detector in seeksim's closed loop: the green box found with OpenCV (an HSV threshold and
the largest contour inside the region's footprint), in place of seed 001's fusion detector. The same
trials, search and scoring run with it (Scenario.run(detector=...)); its table is printed beside the
fusion detector's.

    PYTHONPATH=build/python python3 scenarios/python/examples/opencv_detector.py [TRIALS]

Needs Debian's python3-opencv (./run.sh installs it). SEEKSIM_MODEL names a trained fusion detector
for the comparison (seeksim train-cpt --out); without it the one this build trains is used.
"""

import os
import sys

import cv2
import numpy as np

import seeksim

BOX = (0.12, 0.08, 0.05)  # the green box's sizes, m (models/objects/green_box.xml): what the user knows
TOP_Z = BOX[2]            # its top face on a z = 0 floor


def project(frame, points_B):
    """Pixels of base-frame points seen in `frame` (its X_BC is the pose the arm reports)."""
    R, t = frame.X_BC[:3, :3], frame.X_BC[:3, 3]
    p_C = (np.asarray(points_B) - t) @ R
    uv = p_C @ frame.K.T
    return uv[:, :2] / uv[:, 2:3]


def floor_point(frame, u, v, z):
    """Where the ray through pixel (u, v) meets the plane z (base frame)."""
    ray_C = np.linalg.solve(frame.K, [u, v, 1.0])
    R, t = frame.X_BC[:3, :3], frame.X_BC[:3, 3]
    ray_B = R @ ray_C
    s = (z - t[2]) / ray_B[2]
    return t + s * ray_B


def green_box_detector(frame, region):
    (cx, cy), (hx, hy) = region.centre, region.half
    corners = [(cx - hx, cy - hy, 0), (cx + hx, cy - hy, 0), (cx + hx, cy + hy, 0), (cx - hx, cy + hy, 0)]
    footprint = np.zeros((frame.height, frame.width), np.uint8)
    cv2.fillPoly(footprint, [np.round(project(frame, corners)).astype(np.int32)], 255)
    hsv = cv2.cvtColor(np.ascontiguousarray(frame.rgb), cv2.COLOR_RGB2HSV)
    green = cv2.inRange(hsv, (40, 90, 40), (85, 255, 255)) & footprint
    contours, _ = cv2.findContours(green, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    if not contours:
        return {"given_present": 0.05, "given_absent": 0.95}
    blob = max(contours, key=cv2.contourArea)
    m = cv2.moments(blob)
    if m["m00"] < 1:
        return {"given_present": 0.05, "given_absent": 0.95}
    u, v = m["m10"] / m["m00"], m["m01"] / m["m00"]
    top = floor_point(frame, u, v, TOP_Z)
    # The blob's area against the box top's area at that distance: a box-sized blob is likely the box.
    distance = np.linalg.norm(top - frame.X_BC[:3, 3])
    expected = frame.K[0, 0] * frame.K[1, 1] * BOX[0] * BOX[1] / distance ** 2
    ratio = m["m00"] / expected
    box_sized = 0.5 < ratio < 1.6
    evidence = {"given_present": 0.9, "given_absent": 0.02} if box_sized else {"given_present": 0.3, "given_absent": 0.3}
    evidence["estimate"] = (top[0], top[1], BOX[2] / 2)
    return evidence


trials = int(sys.argv[1]) if len(sys.argv) > 1 else 5
scenario = seeksim.Scenario.load("st12_green_box", trials=trials, model=os.environ.get("SEEKSIM_MODEL"))
rows = [("fusion (seed 001)", scenario.run()), ("OpenCV (this file)", scenario.run(detector=green_box_detector))]
print(f"{'detector':<20} {'success':>7} {'false FOUND':>11} {'false absent':>12} {'snapshots median':>16} {'error mm median':>15}")
for name, r in rows:
    print(f"{name:<20} {r['success_rate']:>7.2f} {r['false_found']:>11} {r['false_absent']:>12} "
          f"{r['snapshots_present_median']:>16.1f} {r['error_mm_median']:>15.1f}")
