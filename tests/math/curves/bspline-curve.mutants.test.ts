/**
 * bsplineCurve where small mistakes hide: both ends of the valid range, interior knots of full
 * multiplicity (where the curve jumps), long knot vectors visited out of order (where a cached
 * interval is reused), intervals so short that their reciprocal overflows, and control points at
 * the edge of the doubles.
 *
 * The oracle is the Cox–de Boor recurrence summed directly (with the interval that holds t found
 * by a linear scan), not the module's power-basis pieces.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bsplineCurve } from '../../../src/math/curves/bspline-curve.ts';
import { expectClose } from '../../support/close.ts';
import { interval, point2 } from '../../support/arbitraries.ts';

type Pt = number[];

/**
 * The knot interval [t_s, t_(s+1)) that holds t, by a linear scan; at the right end of the valid
 * range, the last non-empty interval before it (the limit from the left).
 */
function spanByScan(knots: readonly number[], order: number, t: number): number {
  const n = knots.length - order;
  if (t === knots[n]) {
    let s = n - 1;
    while (!(knots[s]! < knots[s + 1]!)) s--;
    return s;
  }
  for (let s = order - 1; s < n; s++) if (knots[s]! <= t && t < knots[s + 1]!) return s;
  throw new Error(`t = ${t} is outside the valid range`);
}

/** b_(i,k)(t) by the Cox–de Boor recurrence, with b_(i,1) = 1 on the interval s only and 0/0 = 0. */
function coxDeBoor(i: number, k: number, knots: readonly number[], t: number, s: number): number {
  if (k === 1) return i === s ? 1 : 0;
  const left = knots[i + k - 1]! - knots[i]!;
  const right = knots[i + k]! - knots[i + 1]!;
  const a = left === 0 ? 0 : ((t - knots[i]!) / left) * coxDeBoor(i, k - 1, knots, t, s);
  const b = right === 0 ? 0 : ((knots[i + k]! - t) / right) * coxDeBoor(i + 1, k - 1, knots, t, s);
  return a + b;
}

/** f(t) = Σ b_(i,k)(t) p_i, summed over every control point. */
function directSum(points: readonly Pt[], order: number, knots: readonly number[], t: number): number[] {
  const s = spanByScan(knots, order, t);
  const f = new Array<number>(points[0]!.length).fill(0);
  points.forEach((p, i) => {
    const b = coxDeBoor(i, order, knots, t, s);
    p.forEach((v, c) => (f[c]! += b * v));
  });
  return f;
}

const MAX = Number.MAX_VALUE;

describe('bsplineCurve: the valid range is closed at both ends, and nothing outside it is evaluated', () => {
  const points = [[0, 0], [1, 2], [3, 3], [4, 1], [6, 2]];
  const knots = [0, 0, 0, 1, 2, 3, 3, 3]; // valid range [0, 3], clamped: the curve starts at p_0 and ends at p_4

  it('refuses t just below the start, as it refuses t just above the end', () => {
    const curve = bsplineCurve(points, 3, knots);
    expect(() => curve.point(-0.5)).toThrow(/^t must be in \[0, 3\], got -0.5/);
    expect(() => curve.point(-Number.MIN_VALUE)).toThrow(/^t must be in \[0, 3\], got -5e-324/);
    expect(() => curve.point(3 + 2 ** -51)).toThrow(/^t must be in \[0, 3\], got 3.000000000000000/);
    // Just inside: both ends are accepted, and a clamped curve is at its end points there.
    expectClose(curve.point(0), [0, 0], 1e-15);
    expectClose(curve.point(3), [6, 2], 1e-12);
  });

  it('refuses t below the start of a range that does not begin at 0', () => {
    const curve = bsplineCurve([[2], [5], [1], [7]], 2, [0, 1, 1, 2, 3, 4]); // valid range [1, 3]
    expect(() => curve.point(0.5)).toThrow(/^t must be in \[1, 3\], got 0.5/);
    expect(() => curve.point(1 - 2 ** -53)).toThrow(/^t must be in \[1, 3\]/);
    expect(curve.point(1)).toEqual([5]); // b_(1,2) is 1 at t = 1: the curve starts at p_1
  });

  it('reaches its last control point at the right end, whichever interval was used before', () => {
    const curve = bsplineCurve(points, 3, knots);
    for (const before of [0.5, 1.5, 0, 2.25, 1]) {
      curve.point(before);
      expectClose(curve.point(3), [6, 2], 1e-12);
    }
  });

  it('at the right end of unclamped knots gives the limit from the left, after a point far to its left', () => {
    const pts = [[0, 0, 1], [1, 2, 0], [3, 3, 1], [4, 1, 2], [6, 2, 0], [7, 0, 1]];
    const uniform = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]; // order 4: valid range [3, 6]
    const curve = bsplineCurve(pts, 4, uniform);
    curve.point(3.25);
    // At t_n of uniform cubic knots the last three points count 1/6, 4/6, 1/6 (the uniform cubic B-spline at its knots).
    const expected = [0, 1, 2].map((c) => (pts[3]![c]! + 4 * pts[4]![c]! + pts[5]![c]!) / 6);
    expectClose(curve.point(6), expected, 1e-12);
    expectClose(curve.point(6), directSum(pts, 4, uniform, 6), 1e-12);
  });
});

describe('bsplineCurve: a knot repeated order times inside the range', () => {
  it('a linear spline jumps at a double knot, and the point at the knot is the one from the right', () => {
    // Order 2, knots [0, 1, 2, 2, 3, 4]: on [1, 2) the curve runs from p_0 to p_1, on [2, 3) from p_2 to p_3.
    const points = [[0, 0], [1, 2], [5, 1], [6, 3]];
    const curve = bsplineCurve(points, 2, [0, 1, 2, 2, 3, 4]);
    expectClose(curve.point(1.5), [0.5, 1], 1e-15);
    expectClose(curve.point(2), [5, 1], 1e-15); // not p_1 = [1, 2], the left limit
    expectClose(curve.point(1.75), [0.75, 1.5], 1e-15);
    expectClose(curve.point(2), [5, 1], 1e-15);
    expectClose(curve.point(2.5), [5.5, 2], 1e-15);
    expectClose(curve.point(3), [6, 3], 1e-15);
  });

  it('a quadratic jumps at a triple knot: before it the curve ends near p_2, from it on it starts at p_3', () => {
    const points = [[0], [4], [8], [100], [104], [108]];
    const knots = [0, 0, 0, 1, 1, 1, 2, 2, 2]; // two Bézier quadratics
    const curve = bsplineCurve(points, 3, knots);
    // On [0, 1): (1 − t)² p_0 + 2t(1 − t) p_1 + t² p_2 = 8t here.
    expectClose(curve.point(0.5), [4], 1e-13);
    expectClose(curve.point(1), [100], 1e-13);
    expectClose(curve.point(1 - 2 ** -40), [8 - 8 * 2 ** -40], 1e-11);
    expectClose(curve.point(1), [100], 1e-13);
    expectClose(curve.point(1.5), [104], 1e-13);
  });
});

describe('bsplineCurve: long knot vectors, intervals visited in any order', () => {
  const n = 12;
  const uniform = (order: number) => Array.from({ length: n + order }, (_, i) => i);
  const zigzag: Pt[] = Array.from({ length: n }, (_, i) => [i, i % 2 === 0 ? 0 : 3, (i * i) % 5]);

  it('matches the Cox–de Boor sum jumping between far intervals (orders 1 to 4, 3D)', () => {
    for (let order = 1; order <= 4; order++) {
      const knots = uniform(order);
      const curve = bsplineCurve(zigzag, order, knots);
      const [lo, hi] = curve.range;
      expect([lo, hi]).toEqual([order - 1, n]);
      // Far right, far left, the middle, back and forth: every interval, none in order.
      const ts = [hi - 0.25, lo + 0.25, (lo + hi) / 2 + 0.1, hi - 1.5, lo + 1.5, lo + 4.75, lo + 2.5, hi - 3.25, lo + 0.5, hi, lo, lo + 5];
      for (const t of ts) expectClose(curve.point(t), directSum(zigzag, order, knots, t), 1e-12, `order ${order}, t = ${t}`);
    }
  });

  it('matches the Cox–de Boor sum for parameters in random order, on non-uniform knots with repeats (2D, order 3)', () => {
    const knots = [0, 0, 0, 0.5, 1, 1, 2.5, 3, 4, 4.5, 4.5, 6, 6, 6];
    fc.assert(
      fc.property(fc.array(point2(), { minLength: 11, maxLength: 11 }), fc.array(interval(0, 6, knots), { minLength: 1, maxLength: 12 }), (points, ts) => {
        const curve = bsplineCurve(points, 3, knots);
        for (const t of ts) expectClose(curve.point(t), directSum(points, 3, knots, t), 1e-11, `t = ${t}`);
      }),
    );
  });
});

describe('bsplineCurve: knot intervals too short for their reciprocal', () => {
  // h = 2⁻¹⁰²⁴: 1/h = 2¹⁰²⁴ overflows a double, so u = (t − t_s)/h must be found by dividing.
  const h = 2 ** -1024;

  it('a line over an interval of length 2⁻¹⁰²⁴ still runs from its first point to its last', () => {
    const curve = bsplineCurve([[0], [10]], 2, [0, 0, h, h]);
    expect(curve.range).toEqual([0, h]);
    expect(curve.point(0)).toEqual([0]);
    expect(curve.point(h / 2)).toEqual([5]);
    expect(curve.point(h / 4)).toEqual([2.5]);
    expect(curve.point(h)).toEqual([10]);
  });

  it('in the plane and in space as well', () => {
    const plane = bsplineCurve([[0, 8], [10, -4]], 2, [0, 0, h, h]);
    expect(plane.point(h / 2)).toEqual([5, 2]);
    const space = bsplineCurve([[0, 8, 1], [10, -4, 3]], 2, [0, 0, h, h]);
    expect(space.point(h / 4)).toEqual([2.5, 5, 1.5]);
  });
});

describe('bsplineCurve: control points at the edge of the doubles', () => {
  // From p_0 = M to p_1 = −M the line's slope −2M overflows, although every point of it is finite.
  const line = (d: number, big: number) => {
    const p0 = Array.from({ length: d }, (_, c) => c + 1);
    const p1 = Array.from({ length: d }, (_, c) => c + 2);
    p0[d - 1] = big;
    p1[d - 1] = -big;
    return bsplineCurve([p0, p1], 2, [0, 0, 1, 1]);
  };

  it('a point that overflows throws a RangeError naming t, in 1 to 4 dimensions', () => {
    for (const d of [1, 2, 3, 4]) {
      const curve = line(d, MAX);
      for (const t of [0, 0.5, 1]) expect(() => curve.point(t), `d = ${d}, t = ${t}`).toThrow(/^t: the curve point overflows a double/);
      expect(() => curve.point(0.5)).toThrow(RangeError);
    }
  });

  it('just inside, a quarter of the largest double, the point is exact', () => {
    for (const d of [1, 2, 3, 4]) {
      const curve = line(d, MAX / 4);
      const p = curve.point(0.5);
      // The midpoint of (c + 1, …, M/4) and (c + 2, …, −M/4).
      expect(p).toEqual([...Array.from({ length: d - 1 }, (_, c) => c + 1.5), 0]);
      expect(curve.point(0)[d - 1]).toBe(MAX / 4);
      expect(curve.point(1)[d - 1]).toBe(-MAX / 4);
    }
  });

  it('a point of the plane or of space that overflows leaves out as it was', () => {
    for (const d of [2, 3]) {
      const out = new Array<number>(d).fill(7);
      expect(() => line(d, MAX).point(0.5, out)).toThrow(/overflows a double/);
      expect(out).toEqual(new Array<number>(d).fill(7));
      const typed = new Float64Array(d).fill(7);
      expect(() => line(d, MAX).point(0.25, typed)).toThrow(/overflows a double/);
      expect([...typed]).toEqual(new Array<number>(d).fill(7));
    }
  });
});

describe('bsplineCurve: out', () => {
  const curve = bsplineCurve([[0, 0, 0], [2, 4, 6]], 2, [0, 0, 1, 1]); // the segment from 0 to (2, 4, 6)

  it('a Float64Array too short is refused, one of exactly 3 or longer is filled and returned', () => {
    expect(() => curve.point(0.5, new Float64Array(2))).toThrow(/^out must hold at least 3 numbers, got a Float64Array of 2/);
    const exact = new Float64Array(3);
    expect(curve.point(0.5, exact)).toBe(exact);
    expect([...exact]).toEqual([1, 2, 3]);
    const longer = new Float64Array([9, 9, 9, 9, 9]);
    expect(curve.point(0.25, longer)).toBe(longer);
    expect([...longer]).toEqual([0.5, 1, 1.5, 9, 9]); // the extra entries are not touched
  });

  it('a plain array grows to the point, or keeps what lies past it', () => {
    const short: number[] = [];
    expect(curve.point(1, short)).toBe(short);
    expect(short).toEqual([2, 4, 6]);
    const longer = [9, 9, 9, 9];
    expect(curve.point(0.5, longer)).toEqual([1, 2, 3, 9]);
    expect(() => curve.point(0.5, new Int32Array(3) as never)).toThrow(/^out must be an array to write the point into, got a Int32Array/);
  });
});
