"""Pictures of the arena for ArenaEnv.render: from above beside the camera image (rgb), or as text (ansi)."""

from __future__ import annotations

import math

import numpy as np

_ARENA_PX = 200  # the arena view is this many pixels square
_CAMERA_SCALE = 5  # camera pixels per image cell
_SHADES = " .:-=+*#%@"


def _paint_box(img, x, y, heading, length, width, colour, m_per_px, centre):
    """Fill the pixels of a rotated box (centre x, y in m, heading in radians) with ``colour``."""
    rows, cols = np.mgrid[0:img.shape[0], 0:img.shape[1]]
    px = (cols - centre) * m_per_px - x
    py = (centre - rows) * m_per_px - y
    c, s = math.cos(heading), math.sin(heading)
    along = px * c + py * s
    across = -px * s + py * c
    img[(np.abs(along) <= length / 2) & (np.abs(across) <= width / 2)] = colour


def rgb_array(scene: dict, obs: np.ndarray) -> np.ndarray:
    """The arena from above (the wall, every present body, food included, the developing robot where it is
    and its heading) beside the camera image scaled up, as uint8 (200, 400, 3)."""
    n = _ARENA_PX
    wall = scene["wall_radius"]
    m_per_px = 2.2 * wall / n
    centre = (n - 1) / 2
    arena = np.full((n, n, 3), 40, np.uint8)
    rows, cols = np.mgrid[0:n, 0:n]
    r = np.hypot(cols - centre, rows - centre) * m_per_px
    arena[r <= wall] = (90, 90, 90)
    arena[np.abs(r - wall) < m_per_px] = (200, 200, 200)
    for x, y, heading, length, width, gray in scene["bodies"]:
        g = int(round(255 * gray))
        _paint_box(arena, x, y, heading, length, width, (g, g, 0), m_per_px, centre)
    length, width = scene["robot"]
    x0, y0 = scene.get("robot_pos", (0.0, 0.0))  # a mobile robot's place; a fixed one's is the centre
    _paint_box(arena, x0, y0, scene["heading"], length, width, (60, 120, 255), m_per_px, centre)
    ux, uy = math.cos(scene["heading"]), math.sin(scene["heading"])
    along = -(x0 * ux + y0 * uy)  # the heading's ray meets the wall at along + sqrt(...) from the robot
    reach = along + math.sqrt(max(0.0, along * along - (x0 * x0 + y0 * y0) + wall * wall))
    for k in range(int(reach / m_per_px)):
        d = k * m_per_px
        x, y = x0 + d * ux, y0 + d * uy
        c = int(round(centre + x / m_per_px))
        rr = int(round(centre - y / m_per_px))
        if 0 <= rr < n and 0 <= c < n:
            arena[rr, c] = (255, 60, 60)
    cam = (np.clip(obs, 0.0, 1.0) * 255).astype(np.uint8)
    cam = np.kron(cam, np.ones((_CAMERA_SCALE, _CAMERA_SCALE), np.uint8))
    panel = np.full((n, n, 3), 20, np.uint8)
    h, w = min(cam.shape[0], n), min(cam.shape[1], n)
    panel[:h, :w] = cam[:h, :w, None]
    return np.concatenate([arena, panel], axis=1)


def ansi(scene: dict, obs: np.ndarray, info: dict) -> str:
    """The camera image as text, one character per cell, under a line of heading, leg and bearing."""
    heading = math.degrees(scene["heading"]) % 360
    head = f"heading {heading:6.1f} deg  leg {info['leg']}"
    if "bearing" in info:  # a world without a leg body has no decoy bearing
        head += f"  decoy bearing {info['bearing']:6.1f} deg  visible {info['visible']}"
    idx = np.clip((obs * (len(_SHADES) - 1)).round().astype(int), 0, len(_SHADES) - 1)
    lines = ["".join(_SHADES[i] for i in row) for row in idx]
    border = "+" + "-" * obs.shape[1] + "+"
    return "\n".join([head, border] + ["|" + line + "|" for line in lines] + [border]) + "\n"
