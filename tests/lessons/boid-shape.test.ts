import { describe, expect, it } from 'vitest';
import { BOID_2D, BOID_3D, boidFloats, writeBoidVertices } from '../../lessons/boids/boid-shape.ts';

type V = [number, number, number];
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V, b: V) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a: V) => Math.sqrt(dot(a, a));
const vertex = (out: Float32Array, boid: number, k: number, floats: number): V => [out[boid * floats + 3 * k]!, out[boid * floats + 3 * k + 1]!, out[boid * floats + 3 * k + 2]!];

describe('boid shapes in world coordinates (what the worker uploads)', () => {
  it('2D: a boid at rest on +x keeps its outline; one turned by θ has it turned by θ and moved to its position, scaled', () => {
    const out = new Float32Array(2 * 9);
    const theta = 2.2;
    writeBoidVertices(out, [0, 0, 5, -3], [4, 0, Math.cos(theta), Math.sin(theta)], 2, 2, 2);
    expect(boidFloats(2)).toBe(9);
    for (let k = 0; k < 3; k++) {
      const [x, y] = [BOID_2D.vertices[3 * k]!, BOID_2D.vertices[3 * k + 1]!];
      expect(vertex(out, 0, k, 9)).toEqual([Math.fround(2 * x), Math.fround(2 * y), 0]);
      const turned = vertex(out, 1, k, 9);
      expect(turned[0]).toBeCloseTo(5 + 2 * (x * Math.cos(theta) - y * Math.sin(theta)), 5);
      expect(turned[1]).toBeCloseTo(-3 + 2 * (x * Math.sin(theta) + y * Math.cos(theta)), 5);
      expect(turned[2]).toBe(0);
    }
  });

  it('2D: a boid with no velocity points along +x rather than vanishing', () => {
    const out = new Float32Array(9);
    writeBoidVertices(out, [1, 1], [0, 0], 1, 2, 1);
    expect(vertex(out, 0, 0, 9)).toEqual([Math.fround(1.9), 1, 0]);
  });

  it('3D: the arrowhead’s tip is 0.8·size ahead along the velocity, its base an equilateral triangle of circumradius 0.45·size square to it, every face facing out', () => {
    const floats = boidFloats(3);
    expect(floats).toBe(5 * 3);
    const velocities: V[] = [[0.3, -1.2, 0.7], [0, 0, -2], [-1, 0.2, 0]];
    const positions: V[] = [[1, 2, 3], [-4, 0, 0.5], [0, 0, 0]];
    const size = 0.9;
    const out = new Float32Array(floats * 3);
    writeBoidVertices(out, positions.flat(), velocities.flat(), 3, 3, size);
    velocities.forEach((vel, i) => {
      const f = vel.map((c) => c / norm(vel)) as V;
      const p = positions[i]!;
      const tip = vertex(out, i, 0, floats);
      const base = vertex(out, i, 1, floats);
      for (let c = 0; c < 3; c++) {
        expect(tip[c]).toBeCloseTo(p[c]! + 0.8 * size * f[c]!, 5);
        expect(base[c]).toBeCloseTo(p[c]! - 0.8 * size * f[c]!, 5);
      }
      for (let k = 0; k < 3; k++) {
        const rim = sub(vertex(out, i, 2 + k, floats), base);
        expect(norm(rim)).toBeCloseTo(0.45 * size, 5);
        expect(dot(rim, f)).toBeCloseTo(0, 5);
        const next = sub(vertex(out, i, 2 + ((k + 1) % 3), floats), base);
        expect(Math.acos(dot(rim, next) / (norm(rim) * norm(next)))).toBeCloseTo((2 * Math.PI) / 3, 4);
      }
      // Each triangle's normal (counter-clockwise) points away from the cone's centre, p.
      const t = BOID_3D.triangles;
      expect(t).toHaveLength(6 * 3);
      for (let j = 0; j < t.length; j += 3) {
        const [a, b, c] = [vertex(out, i, t[j]!, floats), vertex(out, i, t[j + 1]!, floats), vertex(out, i, t[j + 2]!, floats)];
        const n = cross(sub(b, a), sub(c, a));
        const centroid = [0, 1, 2].map((q) => (a[q]! + b[q]! + c[q]!) / 3) as V;
        expect(dot(n, sub(centroid, p))).toBeGreaterThan(0);
      }
    });
  });
});
