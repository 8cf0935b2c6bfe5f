#!/usr/bin/env python3
"""Writes tumbler.obj (a glass: solid between an outer and an inner wall, with a thick base) and tumbler-water.obj
(the water in it, whose side and bottom are the glass's inner wall and inner base: the same vertices, wound the other
way). Both closed, counter-clockwise seen from outside, with vertex normals on the walls. Run: python3 tumbler.py"""
import math

SEGMENTS = 48
OUTER, INNER, HEIGHT, BASE, WATER = 1.0, 0.9, 2.4, 0.2, 1.6  # radii, rim height, inner base height, water level


def ring(r, y):
    return [(r * math.cos(2 * math.pi * i / SEGMENTS), y, -r * math.sin(2 * math.pi * i / SEGMENTS)) for i in range(SEGMENTS)]


class Obj:
    def __init__(self):
        self.v, self.vn, self.f = [], [], []

    def vertices(self, points):
        start = len(self.v) + 1
        self.v += points
        return start

    def normal(self, n):
        self.vn.append(n)
        return len(self.vn)

    def wall(self, lower, upper, outward):
        """A band between two rings of equal radius; normals away from the axis (outward) or towards it."""
        a, b = self.vertices(lower), self.vertices(upper)
        for i in range(SEGMENTS):
            j = (i + 1) % SEGMENTS
            ni = self.normal(self.radial(lower[i], outward))
            nj = self.normal(self.radial(lower[j], outward))
            quad = [(a + i, ni), (a + j, nj), (b + j, nj), (b + i, ni)]
            self.f.append(quad if outward else quad[::-1])

    def radial(self, p, outward):
        r = math.hypot(p[0], p[2])
        s = 1 if outward else -1
        return (s * p[0] / r, 0.0, s * p[2] / r)

    def disk(self, points, up):
        """A fan over a ring around its centre, facing +y (up) or -y."""
        y = points[0][1]
        c = self.vertices([(0.0, y, 0.0)])
        a = self.vertices(points)
        n = self.normal((0.0, 1.0 if up else -1.0, 0.0))
        for i in range(SEGMENTS):
            j = (i + 1) % SEGMENTS
            tri = [(c, n), (a + i, n), (a + j, n)]
            self.f.append(tri if up else tri[::-1])

    def annulus(self, inner, outer, up):
        a, b = self.vertices(inner), self.vertices(outer)
        n = self.normal((0.0, 1.0 if up else -1.0, 0.0))
        for i in range(SEGMENTS):
            j = (i + 1) % SEGMENTS
            quad = [(a + i, n), (b + i, n), (b + j, n), (a + j, n)]
            self.f.append(quad if up else quad[::-1])

    def write(self, path, comment):
        with open(path, "w") as out:
            out.write(f"# {comment}\n# Written by tumbler.py.\n")
            for p in self.v:
                out.write("v %.6f %.6f %.6f\n" % p)
            for n in self.vn:
                out.write("vn %.6f %.6f %.6f\n" % n)
            for face in self.f:
                out.write("f " + " ".join(f"{v}//{n}" for v, n in face) + "\n")


glass = Obj()
glass.wall(ring(OUTER, 0), ring(OUTER, HEIGHT), outward=True)
glass.annulus(ring(INNER, HEIGHT), ring(OUTER, HEIGHT), up=True)  # the rim
glass.wall(ring(INNER, BASE), ring(INNER, HEIGHT), outward=False)  # the inner wall faces the cavity
glass.disk(ring(INNER, BASE), up=True)  # the inner base
glass.disk(ring(OUTER, 0), up=False)  # the foot
glass.write("tumbler.obj", "A glass tumbler: outer radius 1, inner 0.9, 2.4 high, base 0.2 thick.")

water = Obj()
water.wall(ring(INNER, BASE), ring(INNER, WATER), outward=True)  # the glass's inner wall, wound the other way
water.disk(ring(INNER, WATER), up=True)  # the surface
water.disk(ring(INNER, BASE), up=False)  # on the glass's inner base
water.write("tumbler-water.obj", "The water in tumbler.obj, filled to 1.6: its side and bottom coincide with the glass.")
