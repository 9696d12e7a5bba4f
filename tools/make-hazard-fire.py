#!/usr/bin/env python3
"""Writes scenes/hazard-fire/deck.obj, the deck of the hazard example (docs/hazards.md):
    python3 tools/make-hazard-fire.py > scenes/hazard-fire/deck.obj
Ship frame (x forward, y to port, z up), metres. A lounge 24 m x 12 m (x -12..12, y -6..6) with
an exit corridor 2 m wide at each end, 10 m long: forward x 12..22, aft x -22..-12, on the
centreline. Floor at z = 6 m, a passenger deck above the waterline (z = 0: a floor there is
drawn under the renderer's sea).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from deck_obj import DeckObj  # noqa: E402

LOUNGE_X, LOUNGE_Y = 12.0, 6.0
CORRIDOR_END, CORRIDOR_HALF = 22.0, 1.0
FLOOR_Z = 6.0

mesh = DeckObj(FLOOR_Z, 2.5)
print("# The deck of the hazard example: a lounge with an exit corridor at each end.")
print(f"# Written by tools/make-hazard-fire.py. Ship frame, metres, z up; floor at z = {FLOOR_Z:g}.")
mesh.floor(-LOUNGE_X, LOUNGE_X, -LOUNGE_Y, LOUNGE_Y)
mesh.floor(LOUNGE_X, CORRIDOR_END, -CORRIDOR_HALF, CORRIDOR_HALF)
mesh.floor(-CORRIDOR_END, -LOUNGE_X, -CORRIDOR_HALF, CORRIDOR_HALF)
print("\n".join(mesh.lines()))
