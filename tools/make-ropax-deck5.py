#!/usr/bin/env python3
"""Writes scenes/ropax-deck5/deck5.obj, the Deck 5 mesh of the shipped RO-RO example:

    python3 tools/make-ropax-deck5.py > scenes/ropax-deck5/deck5.obj

Ship frame (x forward, y to port, z up), metres, origin at P (midships, centreline, waterline).
The part of Deck 5 the example walks: the aft accommodation block with its two cabin corridors,
and the lounge forward of it that serves as assembly station. Floor at z = 12.5 m.
"""
import os
import sys

Z = 12.5
H = 2.5  # deck height to the ceiling, for the walls

X_AFT, X_LOUNGE, X_FWD = -20.0, -6.0, 10.0   # block aft end, cabins/lounge boundary, block forward end
Y = 12.0                                    # half breadth of the accommodation block
CORRIDOR = (3.5, 5.3)                        # |y| of each cabin corridor's sides: 1.8 m wide

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from deck_obj import DeckObj  # noqa: E402

mesh = DeckObj(Z, H)
floor, box = mesh.floor, mesh.box

print("# Deck 5 of the generic RO-RO passenger ship: aft accommodation block and lounge.")
print("# Written by tools/make-ropax-deck5.py. Ship frame, metres, z up; floor at z = %.1f m." % Z)
print("# Floor: x %.0f..%.0f m, y -%.0f..%.0f m. Cabin blocks x %.0f..%.0f m: outboard |y| > %.1f, centre |y| < %.1f;"
      % (X_AFT, X_FWD, Y, Y, X_AFT, X_LOUNGE, CORRIDOR[1], CORRIDOR[0]))
print("# between them the port and starboard corridors (1.8 m wide) lead into the lounge, x %.0f..%.0f m." % (X_LOUNGE, X_FWD))
# The floor: the lounge, and the two corridors (the cabins are not walked in this example).
floor(X_LOUNGE, X_FWD, -Y, Y)
floor(X_AFT, X_LOUNGE, CORRIDOR[0], CORRIDOR[1])
floor(X_AFT, X_LOUNGE, -CORRIDOR[1], -CORRIDOR[0])
box(X_AFT, X_LOUNGE, CORRIDOR[1], Y)             # port cabins
box(X_AFT, X_LOUNGE, -CORRIDOR[0], CORRIDOR[0])  # centre cabins
box(X_AFT, X_LOUNGE, -Y, -CORRIDOR[1])           # starboard cabins
print("\n".join(mesh.lines()))
