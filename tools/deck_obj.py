"""A deck's OBJ mesh as the scene generators in tools/ write it: floor quads where people walk,
wall boxes (no floor under them, no roof) where they do not. Ship frame, metres, z up."""


class DeckObj:
    def __init__(self, z, wall_height):
        self.z, self.h = z, wall_height
        self.verts, self.faces = [], []

    def quad(self, a, b, c, d):
        base = len(self.verts)
        self.verts.extend([a, b, c, d])
        self.faces.append((base + 1, base + 2, base + 3, base + 4))

    def floor(self, x0, x1, y0, y1):
        z = self.z
        self.quad((x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z))

    def box(self, x0, x1, y0, y1):
        """The walls of a block from the floor to wall_height above it (cabins, a counter)."""
        z0, z1 = self.z, self.z + self.h
        self.quad((x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1))
        self.quad((x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1))
        self.quad((x1, y1, z0), (x0, y1, z0), (x0, y1, z1), (x1, y1, z1))
        self.quad((x0, y1, z0), (x0, y0, z0), (x0, y0, z1), (x0, y1, z1))

    def lines(self):
        return ["v %.3f %.3f %.3f" % v for v in self.verts] + ["f %d %d %d %d" % f for f in self.faces]
