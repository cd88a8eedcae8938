/**
 * The B-spline evaluator's caches and fast paths, checked against an independent de Boor
 * evaluation written here (never against the module's own output).
 *
 * The evaluator keeps, per knot array, a checked copy of the knots and one cached piece per
 * knot interval (its B-spline polynomials, and for orders other than 3 and 4 the curve's own
 * coefficients with a copy of the control points they came from). Every test below runs a
 * sequence of calls that fills, reuses and invalidates those caches — in-place edits of knots
 * and points, other dimensions and counts, several curves in turn, `out` arrays — and compares
 * each answer with de Boor's algorithm on the inputs as they are at that call.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { buildBasis, evaluateBSpline, evaluateBSplineMany, MAX_SAMPLES } from '../../../src/math/curves/bspline-evaluator.ts';
import { expectClose } from '../../support/close.ts';
import { interior, point } from '../../support/arbitraries.ts';

type Pts = (number[] | null)[];

/** Span s with t_s ≤ t < t_(s+1), by linear scan; at t = t_n the last non-empty interval (limit from the left). */
function spanByScan(order: number, knots: readonly number[], t: number): number {
  const n = knots.length - order;
  if (t >= knots[n]!) {
    let s = n - 1;
    while (knots[s] === knots[s + 1]) s--;
    return s;
  }
  let s = order - 1;
  while (!(t < knots[s + 1]!)) s++;
  return s;
}

/** De Boor's algorithm (the triangle of convex combinations): the independent oracle. */
function deBoor(points: readonly (readonly number[])[], order: number, knots: readonly number[], t: number): number[] {
  const p = order - 1;
  const s = spanByScan(order, knots, t);
  const q = Array.from({ length: order }, (_, j) => points[s - p + j]!.slice());
  for (let r = 1; r <= p; r++) {
    for (let j = p; j >= r; j--) {
      const i = s - p + j;
      const alpha = (t - knots[i]!) / (knots[i + p + 1 - r]! - knots[i]!);
      q[j] = q[j]!.map((x, c) => (1 - alpha) * q[j - 1]![c]! + alpha * x);
    }
  }
  return q[p]!;
}

const uniform = (count: number, start = 0) => Array.from({ length: count }, (_, i) => start + i);
/** Points with distinct, non-collinear coordinates (a modular pattern), d per point. */
function makePoints(n: number, d: number, salt = 0): number[][] {
  return Array.from({ length: n }, (_, i) => Array.from({ length: d }, (_, c) => ((i * 7 + c * 3 + salt) % 11) - 5 + 0.25 * c + 0.125 * i));
}

/** Evaluates with the module and checks against de Boor on a fresh copy of the inputs. */
function check(points: Pts, order: number, knots: number[], t: number, label: string, tolerance = 1e-11): number[] {
  const got = evaluateBSpline(points as number[][], order, knots, t);
  expectClose(got, deBoor(points as number[][], order, knots.slice(), t), tolerance, label);
  return got;
}

/** Evaluates a throwaway curve so that the next call cannot take the "same curve as last time" path. */
const ELSEWHERE_POINTS = [[0], [1], [2]];
const ELSEWHERE_KNOTS = [0, 1, 2, 3, 4];
function elsewhere(): void {
  // Always the same arrays, so that this curve holds one cache slot and evicts nothing else.
  expect(evaluateBSpline(ELSEWHERE_POINTS, 2, ELSEWHERE_KNOTS, 1.5)).toEqual([0.5]);
}

describe('the knots a point does not depend on (local support)', () => {
  // The contract (bspline.ts, bsplinePoint): a new knot vector is checked in full, then on each
  // call the knots around t. The first and the last knot never shape the curve on its valid
  // range, so an in-place edit of them changes no point and is not an error until a call that
  // checks the whole vector (bsplinePoints, or a t outside the range).
  const order = 4;
  const n = 8;
  const ts = [3, 3.5, 4, 5.25, 6.75, 7.5, 8];

  function scenario(others: number, label: string): void {
    const knots = uniform(n + order);
    const points = makePoints(n, 2);
    for (const t of ts) check(points, order, knots, t, `${label} warm t=${t}`);
    // Fill the other cache slots with curves of the same order and point count.
    const rest = Array.from({ length: others }, (_, k) => uniform(n + order, 0).map((x, i) => (i >= 3 && i <= 8 ? x + 0.01 * (k + 1) * (i - 2) : x)));
    for (const r of rest) check(points, order, r, 5.5, `${label} other curve`);
    knots[0] = Number.NaN;
    knots[n + order - 1] = -100; // now the vector decreases at its end
    for (const t of ts) {
      elsewhere();
      check(points, order, knots, t, `${label} after editing the end knots, t=${t} (another curve in between)`);
      check(points, order, knots, t, `${label} after editing the end knots, t=${t} (same curve again)`);
    }
    for (const r of rest) check(points, order, r, 4.5, `${label} other curve again`);
    for (const t of ts) check(points, order, knots, t, `${label} after the other curves, t=${t}`);
    // The whole vector is checked by the many-point call and for a t outside the range.
    expect(() => evaluateBSplineMany(points, order, knots, [4])).toThrow(/knots\[0\] must be a finite number, got NaN/);
    expect(() => evaluateBSpline(points, order, knots, 9)).toThrow(/knots\[0\] must be a finite number, got NaN/);
  }

  it('editing t_0 and t_last in place changes no point, with the cache slots full of similar curves', () => {
    // Run with the curve admitted at two different slot positions (one more admission shifts it).
    // At most 6 others: with this curve and the one elsewhere() uses, the 8 slots are full.
    scenario(6, 'A');
    scenario(5, 'B');
    scenario(6, 'C');
    scenario(3, 'D');
  });

  it('the same holds for quadratics, linear and order-5 curves, and in one dimension', () => {
    for (const [order, d] of [[3, 2], [2, 3], [5, 1], [5, 4], [3, 1]] as const) {
      const m = 9;
      const knots = uniform(m + order);
      const points = makePoints(m, d, order);
      const lo = order - 1;
      const sample = [lo, lo + 0.5, (lo + m) / 2, m - 0.25, m];
      for (const t of sample) check(points, order, knots, t, `order ${order} warm`);
      knots[0] = Number.NaN;
      knots[m + order - 1] = Number.NaN;
      for (const t of sample) {
        check(points, order, knots, t, `order ${order} d ${d} t=${t} same curve`);
        elsewhere();
        check(points, order, knots, t, `order ${order} d ${d} t=${t} after another curve`);
      }
      expect(() => evaluateBSplineMany(points, order, knots, [lo + 1])).toThrow(/knots\[0\] must be a finite number/);
    }
  });

  it('a control point far from t is not read, and is reported once a point uses it', () => {
    for (const [order, d] of [[4, 2], [3, 1], [5, 3], [2, 1]] as const) {
      const m = 12;
      const knots = uniform(m + order);
      const points: Pts = makePoints(m, d, 1);
      const t = order - 1 + 0.5; // uses points 0 … order − 1 only
      check(points, order, knots, t, `order ${order} warm`);
      points[m - 1] = points[m - 1]!.map(() => Number.NaN);
      elsewhere();
      check(points, order, knots, t, `order ${order}, d ${d}, a far point is NaN`);
      check(points, order, knots, t, `order ${order}, d ${d}, a far point is NaN, again`);
      expect(() => evaluateBSpline(points as number[][], order, knots, m)).toThrow(new RegExp(`points\\[${m - 1}\\]\\[0\\] must be a finite number, got NaN`));
    }
  });

  it('the same for a curve with the largest allowed point count', () => {
    const m = 100_000;
    const knots = uniform(m + 3);
    const points = Array.from({ length: m }, (_, i) => [i % 5]);
    check(points, 3, knots, 2.5, 'warm');
    points[m - 1] = [Number.NaN];
    elsewhere();
    check(points, 3, knots, 2.5, 'a far point is NaN');
    elsewhere();
    check(points, 3, knots, 3.25, 'a far point is NaN, next interval');
  });
});

describe('knots edited in place inside the cached window', () => {
  it('shifting or scaling every knot in place moves the curve with them', () => {
    for (const order of [2, 3, 4, 5]) {
      const m = 8;
      const knots = uniform(m + order);
      const points = makePoints(m, 2, 2);
      const t = order - 1 + 1.5;
      check(points, order, knots, t, `order ${order} warm`);
      check(points, order, knots, t, `order ${order} warm again`);
      for (let i = 0; i < knots.length; i++) knots[i] = knots[i]! + 0.375; // every knot differs from the copy
      check(points, order, knots, t, `order ${order} shifted`);
      elsewhere();
      check(points, order, knots, t + 0.5, `order ${order} shifted, slow path`);
      for (let i = 0; i < knots.length; i++) knots[i] = knots[i]! * 1.5;
      check(points, order, knots, t * 1.5 - 0.125, `order ${order} scaled`);
      expectClose(Array.from(evaluateBSplineMany(points, order, knots, [t * 1.5])), deBoor(points, order, knots.slice(), t * 1.5), 1e-11, `order ${order} many`);
    }
  });

  it('every knot of the window, edited in place, is seen on the next call (orders 1 to 6)', () => {
    for (const order of [1, 2, 3, 4, 5, 6]) {
      const m = 9;
      const base = uniform(m + order);
      const knots = base.slice();
      const points = makePoints(m, 3, order);
      const s = order - 1 + 2;
      const t = s + 0.4;
      for (let i = Math.max(0, s - order + 1); i <= Math.min(knots.length - 1, s + order); i++) {
        check(points, order, knots, t, `order ${order} warm for knot ${i}`);
        const lo = i > 0 ? knots[i - 1]! : knots[i]! - 1;
        const hi = i + 1 < knots.length ? knots[i + 1]! : knots[i]! + 1;
        knots[i] = lo + 0.3 * (hi - lo);
        check(points, order, knots, t, `order ${order}, knot ${i} moved (same curve)`);
        check(points, order, knots, t, `order ${order}, knot ${i} moved, again`);
        knots[i] = base[i]!;
        elsewhere();
        check(points, order, knots, t, `order ${order}, knot ${i} put back`);
      }
    }
  });

  it('a knot pushed onto the array in place makes the vector the wrong length, and says so', () => {
    for (const order of [2, 3, 4, 5]) {
      const m = 6;
      const knots = uniform(m + order);
      const points = makePoints(m, 2);
      const t = order - 1 + 0.5;
      check(points, order, knots, t, `order ${order} warm`);
      check(points, order, knots, t, `order ${order} warm again`);
      knots.push(knots.length);
      const message = new RegExp(`knots must hold n \\+ order = ${m} \\+ ${order} = ${m + order} values, got ${m + order + 1}`);
      expect(() => evaluateBSpline(points, order, knots, t)).toThrow(message);
      expect(() => evaluateBSpline(points, order, knots, t)).toThrow(message);
      knots.pop();
      check(points, order, knots, t, `order ${order} after the pop`);
    }
  });

  it('one knot array grown in place serves a curve of higher order, or of more points', () => {
    const knots = uniform(8); // order 3 with 5 points
    const five = makePoints(5, 2);
    check(five, 3, knots, 3.5, 'quadratic');
    elsewhere();
    check(five, 3, knots, 3.5, 'quadratic, slow path');
    knots.push(8); // 9 knots: order 4 with 5 points
    check(five, 4, knots, 3.5, 'cubic on the grown array');
    elsewhere();
    check(five, 4, knots, 4.5, 'cubic on the grown array, slow path');
    knots.push(9); // 10 knots: order 4 with 6 points
    const six = makePoints(6, 2, 3);
    check(six, 4, knots, 4.5, 'cubic with one more point');
    elsewhere();
    check(six, 4, knots, 5.5, 'cubic with one more point, slow path');
    knots.push(10); // 11 knots: order 4 with 7 points, then order 5 with 6
    check(makePoints(7, 2, 4), 4, knots, 6.5, 'seven points');
    check(six, 5, knots, 5.5, 'order 5 with six points');
  });
});

describe('wrong calls right after good ones (the same arrays, so the cache is warm)', () => {
  it('the wrong order, or one point more or fewer, is refused by the knot count', () => {
    const knots = uniform(10);
    const points = makePoints(6, 2);
    check(points, 4, knots, 5.5, 'cubic');
    expect(() => evaluateBSpline(points, 3, knots, 5.5)).toThrow(/knots must hold n \+ order = 6 \+ 3 = 9 values, got 10/);
    check(points, 4, knots, 5.5, 'cubic again');
    expect(() => evaluateBSpline(points, 5, knots, 5.5)).toThrow(/knots must hold n \+ order = 6 \+ 5 = 11 values, got 10/);
    check(points, 4, knots, 5.5, 'cubic again');
    expect(() => evaluateBSpline([...points, [1, 1]], 4, knots, 5.5)).toThrow(/knots must hold n \+ order = 7 \+ 4 = 11 values, got 10/);
    check(points, 4, knots, 5.5, 'cubic again');
    expect(() => evaluateBSpline(points.slice(0, 5), 4, knots, 5.5)).toThrow(/knots must hold n \+ order = 5 \+ 4 = 9 values, got 10/);
    const p7 = makePoints(7, 2);
    check(p7, 3, knots, 4.5, 'quadratic with seven points');
    expect(() => evaluateBSpline(p7, 2, knots, 4.5)).toThrow(/knots must hold n \+ order = 7 \+ 2 = 9 values, got 10/);
    check(points, 4, knots, 5.5, 'cubic again');
    expect(() => evaluateBSpline(points, 4, knots, '5.5' as unknown as number)).toThrow(/t must be a number, got "5.5"/);
    check(makePoints(5, 2), 5, knots, 4.5, 'order 5');
    expect(() => evaluateBSpline(makePoints(5, 2), 5, knots, '4.5' as unknown as number)).toThrow(/t must be a number, got "4.5"/);
  });

  it('knots passed as a typed array are refused even with the values of the cached array', () => {
    for (const order of [2, 3, 4, 5]) {
      const knots = uniform(7 + order);
      const points = makePoints(7, 2);
      check(points, order, knots, order + 0.5, `order ${order}`);
      expect(() => evaluateBSpline(points, order, new Float64Array(knots) as unknown as number[], order + 0.5)).toThrow(/knots must be an array of numbers, got a Float64Array/);
    }
  });

  it('curves that share knot values but not order or point count are each evaluated at their own order', () => {
    const values = uniform(8);
    const a = makePoints(5, 2, 1); // order 3
    const b = makePoints(4, 2, 2); // order 4
    const c = makePoints(6, 2, 3); // order 2
    for (let k = 0; k <= 8; k++) {
      const t = 3 + (k % 2) * 0.25 + (k > 4 ? 0.5 : 0);
      check(a, 3, values, 2 + t / 4, `order 3, k=${k}`);
      check(b, 4, values, t, `order 4 on the same array, k=${k}`);
      check(b, 4, values.slice(), t, `order 4 on a copy, k=${k}`);
      check(c, 2, values, 1 + t / 2, `order 2 on the same array, k=${k}`);
    }
  });
});

describe('missing, mis-sized and non-finite control points on the fast paths', () => {
  // Each call is made twice: right after a good call on the same interval (the fast path), and
  // after another curve (the slow path). Either way the full validator names the bad point.
  const cases = [
    { order: 4, d: 2 },
    { order: 4, d: 3 },
    { order: 3, d: 2 },
    { order: 3, d: 3 },
    { order: 4, d: 1 },
    { order: 3, d: 4 },
    { order: 5, d: 3 },
    { order: 5, d: 2 },
    { order: 5, d: 1 },
    { order: 2, d: 4 },
    { order: 6, d: 2 },
  ];
  const m = 10;

  it('a point set to null is named, whichever point of the interval it is', () => {
    for (const { order, d } of cases) {
      const knots = uniform(m + order);
      const points: Pts = makePoints(m, d);
      const s = order + 2;
      const t = s + 0.5;
      for (let j = s - order + 1; j <= s; j++) {
        check(points, order, knots, t, `order ${order} d ${d} warm`);
        check(points, order, knots, t, `order ${order} d ${d} warm again`);
        const keep = points[j]!;
        points[j] = null;
        const message = new RegExp(`points\\[${j}\\] must be an array of coordinates, got null`);
        expect(() => evaluateBSpline(points as number[][], order, knots, t), `order ${order} d ${d} point ${j}`).toThrow(message);
        elsewhere();
        expect(() => evaluateBSpline(points as number[][], order, knots, t)).toThrow(message);
        points[j] = keep;
      }
      check(points, order, knots, t, `order ${order} d ${d} restored`);
      const first = points[0]!;
      points[0] = null; // not used at t, but the full check requires it
      expect(() => evaluateBSpline(points as number[][], order, knots, t), `order ${order} d ${d} points[0]`).toThrow(/points\[0\] must be an array of coordinates, got null/);
      points[0] = first;
    }
  });

  it('a point that gains or loses a coordinate in place is named with both dimensions', () => {
    for (const { order, d } of cases) {
      const knots = uniform(m + order);
      const points = makePoints(m, d, 5);
      const s = order + 2;
      const t = s + 0.25;
      for (let j = s - order + 1; j <= s; j++) {
        check(points, order, knots, t, `order ${order} d ${d} warm`);
        check(points, order, knots, t, `order ${order} d ${d} warm again`);
        points[j]!.push(7);
        const longer = new RegExp(`points\\[${j}\\] has ${d + 1} coordinates but points\\[0\\] has ${d}`);
        expect(() => evaluateBSpline(points, order, knots, t), `order ${order} d ${d} point ${j} longer`).toThrow(longer);
        expect(() => evaluateBSpline(points, order, knots, t)).toThrow(longer);
        points[j]!.pop();
        check(points, order, knots, t, `order ${order} d ${d} point ${j} back`);
        if (d > 1) {
          const last = points[j]!.pop()!;
          expect(() => evaluateBSpline(points, order, knots, t)).toThrow(new RegExp(`points\\[${j}\\] has ${d - 1} coordinates but points\\[0\\] has ${d}`));
          points[j]!.push(last);
        }
      }
      // points[0] is not used at t but sets the dimension: one more coordinate there makes every
      // used point the odd one out.
      check(points, order, knots, t, `order ${order} d ${d} before points[0] grows`);
      points[0]!.push(1);
      expect(() => evaluateBSpline(points, order, knots, t), `order ${order} d ${d} points[0] longer`).toThrow(new RegExp(`points\\[1\\] has ${d} coordinates but points\\[0\\] has ${d + 1}`));
      points[0]!.pop();
      check(points, order, knots, t, `order ${order} d ${d} points[0] back`);
    }
  });

  it('every point of the interval gaining a coordinate at once is named too', () => {
    for (const { order, d } of cases) {
      const knots = uniform(m + order);
      const points = makePoints(m, d, 8);
      const s = order + 2;
      const t = s + 0.5;
      check(points, order, knots, t, `order ${order} d ${d} warm`);
      check(points, order, knots, t, `order ${order} d ${d} warm again`);
      for (let j = s - order + 1; j <= s; j++) points[j]!.push(0);
      const message = new RegExp(`points\\[${s - order + 1}\\] has ${d + 1} coordinates but points\\[0\\] has ${d}`);
      expect(() => evaluateBSpline(points, order, knots, t), `order ${order} d ${d}`).toThrow(message);
      expect(() => evaluateBSpline(points, order, knots, t), `order ${order} d ${d}, again`).toThrow(message);
    }
  });

  it('a coordinate set to NaN or Infinity is named', () => {
    for (const { order, d } of cases) {
      const knots = uniform(m + order);
      const points = makePoints(m, d, 4);
      const s = order + 1;
      const t = s + 0.75;
      for (let j = s - order + 1; j <= s; j++) {
        for (let c = 0; c < d; c++) {
          check(points, order, knots, t, `order ${order} d ${d} warm`);
          check(points, order, knots, t, `order ${order} d ${d} warm again`);
          const keep = points[j]![c]!;
          for (const bad of [Number.NaN, Number.POSITIVE_INFINITY]) {
            points[j]![c] = bad;
            const message = new RegExp(`points\\[${j}\\]\\[${c}\\] must be a finite number, got ${bad}`);
            expect(() => evaluateBSpline(points, order, knots, t), `order ${order} d ${d} point ${j} coordinate ${c} = ${bad}`).toThrow(message);
            expect(() => evaluateBSpline(points, order, knots, t)).toThrow(message);
          }
          points[j]![c] = keep;
        }
      }
    }
  });

  it('points that are not arrays, or no points, are refused by name', () => {
    const knots = uniform(7);
    expect(() => evaluateBSpline(null as unknown as number[][], 3, knots, 3)).toThrow(/points must be an array of points, got null/);
    expect(() => evaluateBSpline([], 3, knots, 3)).toThrow(/points must hold at least 1 point, got 0/);
    expect(() => evaluateBSpline([null, [1, 2], [3, 4], [5, 6]] as unknown as number[][], 3, knots, 3)).toThrow(/points\[0\] must be an array of coordinates, got null/);
    // A string has a length but is no point, even where the curve does not use points[0].
    const pts = ['ab', [0, 1], [2, 3], [4, 5]] as unknown as number[][];
    expect(() => evaluateBSpline(pts, 3, knots, 3.5)).toThrow(/points\[0\] must be an array of coordinates, got "ab"/);
    expect(() => evaluateBSpline(pts, 2, uniform(6), 3.5)).toThrow(/points\[0\] must be an array of coordinates, got "ab"/);
    const many = Array.from({ length: 100_001 }, () => [0]);
    expect(() => evaluateBSpline(many, 3, uniform(100_004), 3)).toThrow(/points must hold at most 100000 points, got 100001/);
  });
});

describe('control points edited in place between calls (the cached coefficients)', () => {
  // Orders other than 3 and 4 cache the curve's coefficients with a copy of the points they were
  // made from. Each edit below changes one coordinate of one point after two calls (the second
  // builds the coefficients) and checks the next two calls against de Boor.
  it('every coordinate of every point of the interval, in dimensions 1 to 4 and orders 1, 2, 5, 6', () => {
    for (const order of [1, 2, 5, 6]) {
      for (const d of [1, 2, 3, 4]) {
        const m = 12;
        const knots = uniform(m + order);
        const s = order + 2;
        const t = s + 0.5;
        // All points equal: a comparison with the wrong points would find nothing changed.
        const points = Array.from({ length: m }, () => Array.from({ length: d }, (_, c) => 1.5 - c));
        for (let j = s - order + 1; j <= s; j++) {
          for (let c = 0; c < d; c++) {
            check(points, order, knots, t, `order ${order} d ${d} warm`);
            check(points, order, knots, t, `order ${order} d ${d} warm again`);
            points[j]![c] = points[j]![c]! + 2;
            check(points, order, knots, t, `order ${order} d ${d} point ${j} coordinate ${c} moved`);
            check(points, order, knots, t, `order ${order} d ${d} point ${j} coordinate ${c} moved, again`);
            points[j]![c] = points[j]![c]! - 2;
          }
        }
        check(points, order, knots, t, `order ${order} d ${d} all back`);
      }
    }
  });

  it('an edit that makes a coordinate equal to a neighbouring coordinate is still seen (order 2, basis 1, 0, −1)', () => {
    // On an interval of uniform knots the linear B-splines are 1 − u and u: their coefficients
    // are the numbers 1, −1, 0, 1, which is what a point compared at the wrong offset would meet.
    const order = 2;
    const knots = uniform(8);
    const t = 3.25; // span 3: points 2 and 3
    const scenarios: { d: number; before: number[][]; j: number; c: number; value: number }[] = [
      { d: 2, before: [[4, 1], [5, 100]], j: 3, c: 1, value: 4 },
      { d: 2, before: [[4, 1], [0, 7]], j: 3, c: 1, value: 1 },
      { d: 3, before: [[4, 1, 0], [5, 100, 1]], j: 3, c: 1, value: 0 },
      { d: 3, before: [[4, 1, 0], [5, 0, 100]], j: 3, c: 2, value: 1 },
      { d: 3, before: [[4, 1, 0], [-1, 0, 9]], j: 3, c: 2, value: 1 },
      { d: 4, before: [[4, 1, 0, -1], [5, -1, 0, 9]], j: 3, c: 3, value: 1 },
      { d: 4, before: [[4, 1, 0, -1], [1, -1, 0, 9]], j: 3, c: 3, value: 1 },
      { d: 1, before: [[4], [9]], j: 3, c: 0, value: 1 },
    ];
    for (const { d, before, j, c, value } of scenarios) {
      const points = makePoints(6, d, 9);
      points[2] = before[0]!.slice();
      points[3] = before[1]!.slice();
      check(points, order, knots, t, `d ${d} warm`);
      check(points, order, knots, t, `d ${d} warm again`);
      points[j]![c] = value;
      check(points, order, knots, t, `d ${d}: points[${j}][${c}] set to ${value}`);
      check(points, order, knots, t, `d ${d}: points[${j}][${c}] set to ${value}, again`);
    }
  });

  it('quadratics and cubics read the points directly: every edit shows at once', () => {
    for (const order of [3, 4]) {
      for (const d of [1, 2, 3, 4]) {
        const m = 9;
        const knots = uniform(m + order);
        const points = makePoints(m, d, 6);
        const s = order + 1;
        const t = s + 0.3;
        for (let j = s - order + 1; j <= s; j++) {
          for (let c = 0; c < d; c++) {
            check(points, order, knots, t, `order ${order} d ${d} warm`);
            points[j]![c] = points[j]![c]! - 3;
            check(points, order, knots, t, `order ${order} d ${d} point ${j}[${c}] moved`);
          }
        }
      }
    }
  });

  it('a random sequence of point drags and knot edits agrees with de Boor at every call (property)', () => {
    fc.assert(
      fc.property(
        fc.constantFrom(2, 3, 4, 5),
        fc.constantFrom(1, 2, 3),
        fc.array(fc.tuple(fc.nat({ max: 2 }), interior(0, 1), point(3, 5)), { minLength: 5, maxLength: 25 }),
        (order, d, steps) => {
          const m = 8;
          const knots = uniform(m + order);
          const points = makePoints(m, d, 2);
          const lo = order - 1;
          for (const [kind, f, moved] of steps) {
            const t = lo + (m - lo) * f;
            if (kind === 0) {
              const j = Math.min(m - 1, Math.floor(f * m));
              points[j] = moved.slice(0, d);
            } else if (kind === 1) {
              const i = lo + 1 + Math.floor(f * (m - lo - 1)) % (m - lo - 1);
              const a = knots[i - 1]!;
              const b = knots[i + 1]!;
              knots[i] = a + (b - a) * (0.25 + 0.5 * f);
            } else {
              elsewhere();
            }
            check(points, order, knots, t, `order ${order} d ${d} step ${kind} at ${t}`, 1e-9);
          }
        },
      ),
      { numRuns: 40 },
    );
  });
});

describe('breaks in the curve at knots of full multiplicity', () => {
  it('at a knot repeated order times the point is the right-hand one, right after a point just left of it', () => {
    for (const order of [2, 3, 4, 5]) {
      // Two Bézier segments joined at t = 1 with no continuity: the curve jumps from p_(k−1) to p_k.
      const knots = [...Array(order).fill(0), ...Array(order).fill(1), ...Array(order).fill(2)];
      const points = makePoints(2 * order, 2, 3);
      for (const left of [0.5, 0.999]) {
        check(points, order, knots, left, `order ${order} just left`);
        const at = check(points, order, knots, 1, `order ${order} at the break`);
        expectClose(at, points[order]!, 1e-12, `order ${order}: the point after the break`);
        elsewhere();
      }
      expectClose(check(points, order, knots, 2, `order ${order} right end`), points[2 * order - 1]!, 1e-12);
      expectClose(Array.from(evaluateBSplineMany(points, order, knots, [0.5, 1, 1.5, 2])), [0.5, 1, 1.5, 2].flatMap((t) => deBoor(points, order, knots, t)), 1e-11);
    }
  });
});

describe('knot intervals too narrow for their inverse length', () => {
  // 1/h overflows for h below about 5.6e−309: the evaluator divides by h instead.
  const h = 1e-309;
  const curves = [
    { order: 2, knots: [-1, -1, 0, h, 1, 2, 2] },
    { order: 3, knots: [-1, -1, -1, 0, h, 1, 2, 2, 2] },
    { order: 4, knots: [-1, -1, -1, -1, 0, h, 1, 2, 2, 2, 2] },
    { order: 5, knots: [-2, -2, -2, -2, -1, 0, h, 1, 2, 3, 3, 3, 3, 3] },
    // Whole curves on [0, h] and [0, 2h]: here the curve crosses all of its points within the
    // narrow interval, so a wrong local parameter shows.
    ...[2, 3, 4, 5].map((order) => ({ order, knots: [...Array(order).fill(0), ...Array(order).fill(h)] })),
    ...[2, 3, 4, 5].map((order) => ({ order, knots: [...Array(order).fill(0), h, ...Array(order).fill(2 * h)] })),
  ];
  it('points inside such an interval are where de Boor puts them, on repeated and alternating calls', () => {
    for (const { order, knots } of curves) {
      expect(1 / h).toBe(Number.POSITIVE_INFINITY);
      const points = makePoints(knots.length - order, 2, order);
      for (const f of [0.5, 0.25, 0.75]) {
        const t = h * f;
        expect(t > 0 && t < h, 'the parameter lies inside the narrow interval').toBe(true);
        for (let k = 0; k < 3; k++) check(points, order, knots, t, `order ${order} at ${f} of the narrow interval, call ${k}`, 1e-9);
        elsewhere();
        check(points, order, knots, t, `order ${order} at ${f}, slow path`, 1e-9);
        const end = knots[knots.length - 1]!;
        const other = end > 1 ? 0.5 : end === h ? 0.9 * h : 1.5 * h;
        expectClose(Array.from(evaluateBSplineMany(points, order, knots, [t, other, t])), [t, other, t].flatMap((x) => deBoor(points, order, knots, x)), 1e-9, `order ${order} many`);
      }
    }
  });
});

describe('curves with many intervals or large points (the cache budget)', () => {
  it('a cubic with 1,000 points (more intervals than cached pieces) is right on every interval', () => {
    const m = 1000;
    const knots = uniform(m + 4);
    const points = makePoints(m, 3, 1);
    const ts: number[] = [];
    for (let s = 3; s < m; s++) ts.push(s + 0.5);
    for (const t of ts) check(points, 4, knots, t, `t=${t}`);
    for (let k = ts.length - 1; k >= 0; k -= 7) check(points, 4, knots, ts[k]!, `backwards t=${ts[k]}`);
    const many = evaluateBSplineMany(points, 4, knots, ts);
    for (let j = 0; j < ts.length; j += 1) expectClose(Array.from(many.subarray(3 * j, 3 * j + 3)), deBoor(points, 4, knots, ts[j]!), 1e-11, `many t=${ts[j]}`);
  });

  it('an order-5 curve keeps its answers when its points change to a dimension that leaves room for one piece', () => {
    const m = 20;
    const knots = uniform(m + 5);
    const flat = makePoints(m, 1, 2);
    const ts = [4.5, 8.5, 12.5, 16.5, 19.5];
    for (const t of ts) check(flat, 5, knots, t, `d 1 t=${t}`);
    const wide = makePoints(m, 2000, 3);
    for (const t of ts) check(wide, 5, knots, t, `d 2000 t=${t}`);
    for (const t of ts) check(flat, 5, knots, t, `d 1 again t=${t}`);
    for (const t of ts) check(makePoints(m, 5, 1), 5, knots, t, `d 5 t=${t}`);
  });

  it('orders above 8 (a larger scratch for the recurrence) are evaluated right', () => {
    for (const order of [9, 10, 12]) {
      const m = order + 4;
      const knots = uniform(m + order);
      const points = makePoints(m, 2, order);
      for (const t of [order - 1 + 0.5, m - 0.5, m]) check(points, order, knots, t, `order ${order} t=${t}`, 1e-10);
      const ts = [order - 1 + 0.25, order + 1.5];
      expectClose(Array.from(evaluateBSplineMany(points, order, knots, ts)), ts.flatMap((t) => deBoor(points, order, knots, t)), 1e-10, `order ${order} many`);
    }
  });

  it('buildBasis writes the k·k power-basis coefficients of the B-splines on an interval', () => {
    // Uniform cubic: on [t_s, t_(s+1)) the four B-splines are (1 − u)³/6, (3u³ − 6u² + 4)/6,
    // (−3u³ + 3u² + 3u + 1)/6 and u³/6 (the uniform basis matrix).
    const K = new Float64Array(uniform(10));
    const into = new Float64Array(3 + 16 + 2).fill(-9);
    buildBasis(K, 4, 5, into, 3);
    const expected = [
      [1, -3, 3, -1],
      [4, 0, -6, 3],
      [1, 3, 3, -3],
      [0, 0, 0, 1],
    ].flat().map((x) => x / 6);
    expectClose(Array.from(into.subarray(3, 19)), expected, 1e-15, 'cubic basis');
    expect([into[0], into[1], into[2], into[19], into[20]]).toEqual([-9, -9, -9, -9, -9]);
    // Order 10: row j evaluated at u must be the B-spline b_(s−9+j) at t_s + u (Cox–de Boor by hand).
    const k = 10;
    const K10 = new Float64Array(uniform(30));
    const B = new Float64Array(k * k);
    buildBasis(K10, k, 14, B, 0);
    const cox = (i: number, order: number, t: number): number => {
      if (order === 1) return K10[i]! <= t && t < K10[i + 1]! ? 1 : 0;
      return ((t - K10[i]!) / (K10[i + order - 1]! - K10[i]!)) * cox(i, order - 1, t) + ((K10[i + order]! - t) / (K10[i + order]! - K10[i + 1]!)) * cox(i + 1, order - 1, t);
    };
    for (const u of [0, 0.3, 0.8]) {
      for (let j = 0; j < k; j++) {
        let v = 0;
        for (let r = k - 1; r >= 0; r--) v = v * u + B[j * k + r]!;
        expectClose(v, cox(14 - 9 + j, k, 14 + u), 1e-12, `order 10 row ${j} at u=${u}`);
      }
    }
  });
});

describe('out arrays', () => {
  it('the point is written into out and out is returned, in every dimension and order', () => {
    for (const order of [2, 3, 4, 5]) {
      for (const d of [1, 2, 3, 4]) {
        const knots = uniform(7 + order);
        const points = makePoints(7, d, 1);
        for (const t of [order + 0.5, order + 0.5, order + 1.25]) {
          const out = new Array<number>(d).fill(-77);
          const got = evaluateBSpline(points, order, knots, t, out);
          expect(got, `order ${order} d ${d}`).toBe(out);
          expectClose(out, deBoor(points, order, knots, t), 1e-11, `order ${order} d ${d} t=${t}`);
        }
      }
    }
  });

  it('bsplinePoints writes count × d numbers into a longer out and leaves the rest alone', () => {
    for (const order of [2, 4, 5]) {
      for (const d of [1, 2, 3]) {
        const knots = uniform(6 + order);
        const points = makePoints(6, d, 2);
        const ts = [order - 1, order - 0.5, 6];
        const out = new Float64Array(ts.length * d + 3).fill(-7);
        expect(evaluateBSplineMany(points, order, knots, ts, out)).toBe(out);
        expectClose(Array.from(out.subarray(0, ts.length * d)), ts.flatMap((t) => deBoor(points, order, knots, t)), 1e-11, `order ${order} d ${d}`);
        expect(Array.from(out.subarray(ts.length * d))).toEqual([-7, -7, -7]);
      }
    }
  });
});

describe('bsplinePoints input checks', () => {
  const knots = uniform(12);
  const points = makePoints(8, 2);
  it('takes parameters as an array or any typed array, and refuses a DataView by name', () => {
    const ts = [3, 4.5, 8];
    const expected = ts.flatMap((t) => deBoor(points, 4, knots, t));
    expectClose(Array.from(evaluateBSplineMany(points, 4, knots, new Float64Array(ts))), expected, 1e-11, 'Float64Array');
    expectClose(Array.from(evaluateBSplineMany(points, 4, knots, new Float32Array(ts))), expected, 1e-11, 'Float32Array');
    expect(() => evaluateBSplineMany(points, 4, knots, new DataView(new ArrayBuffer(16)) as unknown as number[])).toThrow(/ts must be an array of parameters, got a DataView/);
  });

  it('names the parameter that is out of range or not a number by its index', () => {
    expect(() => evaluateBSplineMany(points, 4, knots, [3, 4, 9])).toThrow(/ts\[2\] must be in \[3, 8\], got 9/);
    expect(() => evaluateBSplineMany(points, 4, knots, [2.5, 4])).toThrow(/ts\[0\] must be in \[3, 8\], got 2.5/);
    expect(() => evaluateBSplineMany(points, 4, knots, [4, 2, 5])).toThrow(/ts\[1\] must be in \[3, 8\], got 2/);
    expect(() => evaluateBSplineMany(points, 4, knots, [4, '5' as unknown as number])).toThrow(/ts\[1\] must be a number, got "5"/);
    expect(() => evaluateBSplineMany(points, 4, knots, [Number.NaN])).toThrow(/ts\[0\] must be a finite number, got NaN/);
  });

  it('evaluates exactly MAX_SAMPLES parameters and refuses one more, naming the count', () => {
    expect(MAX_SAMPLES).toBe(1_000_000);
    const line = [[0], [1]];
    const ts = new Float64Array(MAX_SAMPLES).map((_, i) => 1 + i / MAX_SAMPLES);
    const got = evaluateBSplineMany(line, 2, [0, 1, 2, 3], ts);
    expect(got.length).toBe(MAX_SAMPLES);
    expect(got[MAX_SAMPLES - 1]).toBeCloseTo((MAX_SAMPLES - 1) / MAX_SAMPLES, 12);
    expect(() => evaluateBSplineMany(line, 2, [0, 1, 2, 3], new Float64Array(MAX_SAMPLES + 1).fill(1.5))).toThrow(/ts must hold at most 1000000 parameters, got 1000001/);
  });
});

describe('coordinates near the largest double', () => {
  // The curve is a convex combination of the points, so it is finite, but the power-basis
  // coefficients of a curve through ±1e308 overflow. Whatever path a call takes, it must
  // return finite numbers or say that the points produce a non-finite point — never return one.
  const huge = [[-1e308, 1e308], [1e308, -1e308], [-1e308, 1e308], [1e308, -1e308], [-1e308, 1e308], [1e308, -1e308]];
  function finiteOrRefused(f: () => ArrayLike<number>, label: string): void {
    let result: ArrayLike<number> | undefined;
    try {
      result = f();
    } catch (error) {
      expect(String(error), label).toMatch(/points produce a non-finite curve point/);
      return;
    }
    for (let i = 0; i < result.length; i++) expect(Number.isFinite(result[i]), `${label}: coordinate ${i} is ${result[i]}`).toBe(true);
  }
  it('the same call gives the same finite point every time, and bsplinePoints agrees', () => {
    // Order 2 through ±1e308: the point at t = 1.5 is the midpoint 0. The cached coefficients
    // (q1 − q0 = 2e308) overflow, and once alternated between 0 and an error on identical calls.
    const points = [[-1e308], [1e308], [-1e308], [1e308]];
    const knots = [0, 1, 2, 3, 4, 5];
    for (let k = 0; k < 4; k++) expect(evaluateBSpline(points, 2, knots, 1.5), `call ${k}`).toEqual([0]);
    expect(Array.from(evaluateBSplineMany(points, 2, knots, [1.5, 2.5]))).toEqual([0, 0]);
    const five = [[1e308, -1e308], [-1e308, 1e308], [1e308, -1e308], [-1e308, 1e308], [1e308, -1e308], [-1e308, 1e308]];
    const k5 = uniform(11);
    for (let k = 0; k < 3; k++) expectClose(evaluateBSpline(five, 5, k5, 5.5), deBoor(five, 5, k5, 5.5), 1e296, `order 5 call ${k}`);
    expectClose(Array.from(evaluateBSplineMany(five, 5, k5, [5.5])), deBoor(five, 5, k5, 5.5), 1e296, 'order 5 many');
  });

  it('single points and many points are finite or refused with the reason', () => {
    for (const order of [2, 3, 4, 5]) {
      const knots = uniform(huge.length + order);
      const ts = [order - 1 + 0.5, order - 1 + 0.5, order, huge.length];
      for (let k = 0; k < 3; k++) for (const t of ts) finiteOrRefused(() => evaluateBSpline(huge, order, knots, t), `order ${order} t=${t} call ${k}`);
      finiteOrRefused(() => evaluateBSplineMany(huge, order, knots, ts), `order ${order} many`);
      const d1 = huge.map((p) => [p[0]!]);
      const d3 = huge.map((p) => [p[0]!, p[1]!, p[0]!]);
      const d4 = huge.map((p) => [p[0]!, p[1]!, p[0]!, p[1]!]);
      for (const pts of [d1, d3, d4]) {
        for (let k = 0; k < 3; k++) finiteOrRefused(() => evaluateBSpline(pts, order, knots, ts[0]!), `order ${order} d ${pts[0]!.length} call ${k}`);
        finiteOrRefused(() => evaluateBSplineMany(pts, order, knots, ts), `order ${order} d ${pts[0]!.length} many`);
      }
    }
  });
});

