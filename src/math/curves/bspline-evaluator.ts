/**
 * Fast evaluation of B-spline curves, the engine behind `bsplinePoint` and `bsplinePoints`.
 *
 * Between two knots a B-spline curve of order k is one polynomial of degree p = k − 1. On the
 * knot interval [t_s, t_(s+1)), with the local parameter u = (t − t_s)/(t_(s+1) − t_s) ∈ [0, 1],
 * each of the k B-splines alive there is a polynomial in u, and so is the curve:
 *
 *     f(t) = Σ_j b_(s−p+j)(u) · p_(s−p+j) = Σ_r a_r u^r,   a_r = Σ_j c_(j,r) · p_(s−p+j)
 *
 * For each knot interval used, a *piece* caches the k × k power-basis coefficients c_(j,r) of
 * its B-splines, which depend on the knots only (the Cox–de Boor recurrence carried out on
 * polynomials in u, O(k³) once per interval). Then:
 *
 * - quadratics and cubics (the common curves) are evaluated straight from the control points:
 *   the k basis values at u by the cached polynomials, then their weighted sum, all in scalars
 *   and straight-line code;
 * - other orders use the curve's own coefficients a_r, also cached in the piece (O(k² · d) from
 *   the c_(j,r)) with a copy of the k control points they were made from, and cost one Horner
 *   evaluation, p multiply-adds per coordinate.
 *
 * Either way a point takes no divisions (the basis-function form of The NURBS Book's A2.2, as
 * in three.js, takes k(k − 1)/2) and no O(k² · d) de Boor triangle. The power basis is safe
 * here because u stays in [0, 1] and both coefficients of every weight of the recurrence lie in
 * [−1, 1].
 *
 * Nothing is computed from stale or unchecked data, and what is checked is everything the
 * result depends on, not a sample of it. A knot vector is checked in full (`knotsAreValid`)
 * the first time it is seen, and copied. On every call the knot array's length and the 2p
 * knots that decide t's interval and its B-splines are compared with the copy; any difference
 * means the vector is checked in full again (a malformed one throws) and every piece is
 * dropped. The control points are read directly, or compared value by value with the copy the
 * piece's coefficients were made from: when they differ the point is summed from the basis
 * values and the new points, and the coefficients are rebuilt only by a later call that finds
 * the same points again (see pieceAt). A
 * fingerprint of a few sampled knots or points would be cheaper, but not safe: what it skips is
 * exactly where a stale answer would come from. A knot changed in place far from t cannot
 * change the point at t (local support), and is seen as soon as a piece that depends on it is
 * used. A non-finite or missing coordinate among the points used makes the result non-finite,
 * and a non-finite result sends the call to the full validator, which names the bad input (as
 * `bezierPoint` does).
 *
 * Each piece is a small Float64Array of its own, so that the hot path reads it at constant
 * offsets (no index arithmetic and overflow checks; that alone is worth about a quarter of a
 * cubic's time). Pieces live in a few reused slots, one per recently used knot array; with
 * `out` a call allocates nothing.
 *
 * @module
 */

import { assertKnots, knotsAreValid, MAX_SPLINE_POINTS, spanOf } from './knots.ts';
import { assertInRange, assertPoints, describeValue, type Point } from '../shared/validate.ts';

/** The most parameters one call of `bsplinePoints` (and so `sampleBSpline`) evaluates. */
export const MAX_SAMPLES = 1_000_000;

// Layout of a piece (one Float64Array per knot interval):
const TAG = 0; // the span s it holds, or −1
const START = 1; // t_s (NaN when the piece is empty, so that no t falls in it)
const END = 2; // t_(s+1) (NaN when empty)
const INVERSE = 3; // 1/(t_(s+1) − t_s), or 0 when that overflows (intervals narrower than ~1e−308): divide instead
const LENGTH = 4; // t_(s+1) − t_s
const WINDOW = 5; // the knots the piece was made from, knots[s − below … s − below + window − 1]
// From slot.basisAt: k·k numbers, the coefficient of u^r in b_(s−p+j) at basisAt + j·k + r.
// From slot.controlsAt (orders other than 3 and 4): the k control points the curve's
// coefficients were made from, k·d numbers, NaN first when there are none so that any
// comparison fails; then, from slot.coefficientsAt, the curve's coefficients a_0 … a_p, k·d numbers.

/** A piece with no interval, for slots that have none yet. */
const NONE = new Float64Array([-1, Number.NaN, Number.NaN, 0, 0]);

/** One knot array (with its order, point count and dimension) as last checked, and its pieces. */
interface Slot {
  knots: readonly number[] | null;
  order: number;
  n: number;
  /** The knots as they were when checked in full. */
  snapshot: Float64Array;
  /** Span s is decided, with its B-splines, by the knots s − below … s − below + window − 1: 2p of them (2 at order 1). */
  below: number;
  window: number;
  /** Dimension the pieces are laid out for, and where their parts start (see the layout above). */
  dimension: number;
  basisAt: number;
  controlsAt: number;
  coefficientsAt: number;
  /** pieces[e] holds span p + e, or another span ≡ p + e modulo pieces.length when a curve has more intervals than fit. */
  pieces: Float64Array[];
  /** The piece used last: the hot path tries it first. */
  last: Float64Array;
}

/** At most about this many cached numbers per slot, so that a huge curve cannot take huge memory. */
const BUDGET = 1 << 15;
const SLOTS = 8;
const slots: Slot[] = Array.from({ length: SLOTS }, () => ({
  knots: null,
  order: 0,
  n: 0,
  snapshot: new Float64Array(0),
  below: 0,
  window: 0,
  dimension: 0,
  basisAt: 0,
  controlsAt: 0,
  coefficientsAt: 0,
  pieces: [],
  last: NONE,
}));
/** The slot used last: the hot path looks here first. */
let current = slots[0] as Slot;
let oldest = 0;
/** Scratch for the polynomial Cox–de Boor recurrence (k × k). */
let work = new Float64Array(64);
/**
 * Where the Horner kernels put a point (d numbers) before the caller copies it out: one
 * Float64Array for every caller, so that their stores stay monomorphic whether the destination
 * is a plain array (`bsplinePoint`) or a Float64Array (`bsplinePoints`).
 */
let R = new Float64Array(4);

/**
 * The slot for this knot array, order, point count and dimension: found by identity, or
 * admitted (checked in full, throwing for malformed knots).
 */
function slotFor(knots: readonly number[], order: number, n: number, d: number): Slot {
  let slot: Slot | undefined;
  for (let k = 0; k < SLOTS && !slot; k++) {
    const candidate = slots[k] as Slot;
    if (candidate.knots === knots && candidate.order === order && candidate.n === n) slot = candidate;
  }
  if (!slot) {
    slot = slots[oldest] as Slot; // replace the least recently admitted
    oldest = (oldest + 1) % SLOTS;
    admit(slot, knots, order, n, d);
  } else if (slot.dimension !== d) layOut(slot, d);
  if (R.length < d) R = new Float64Array(d);
  return (current = slot);
}

/**
 * Checks the knots in full (throwing a RangeError that names what is wrong), copies them and
 * empties the slot, laid out for points of dimension d.
 */
function admit(slot: Slot, knots: readonly number[], order: number, n: number, d: number): void {
  slot.knots = null; // until the checks pass
  if (!knotsAreValid(n, order, knots)) assertKnots(n, order, knots);
  const count = n + order;
  if (slot.snapshot.length !== count) slot.snapshot = new Float64Array(count);
  slot.snapshot.set(knots);
  const p = order - 1;
  slot.below = p === 0 ? 0 : p - 1;
  slot.window = p === 0 ? 2 : 2 * p;
  slot.order = order;
  slot.n = n;
  slot.knots = knots;
  layOut(slot, d);
}

/** Lays the pieces out for points of dimension d and empties them all. */
function layOut(slot: Slot, d: number): void {
  const k = slot.order;
  slot.dimension = d;
  slot.basisAt = WINDOW + slot.window;
  slot.controlsAt = slot.basisAt + k * k;
  slot.coefficientsAt = slot.controlsAt + k * d;
  const size = slot.coefficientsAt + k * d;
  const capacity = Math.max(1, Math.min(slot.n - k + 1, Math.floor(BUDGET / size)));
  const pieces = slot.pieces;
  pieces.length = Math.min(pieces.length, capacity);
  for (let e = 0; e < capacity; e++) {
    let piece = pieces[e];
    if (piece === undefined || piece.length !== size) pieces[e] = piece = new Float64Array(size);
    piece[TAG] = -1;
    piece[START] = Number.NaN;
    piece[END] = Number.NaN;
  }
  slot.last = NONE;
}

/**
 * The piece of t's span, with its knot part (ends, knot window, B-spline coefficients) filled
 * in, which becomes `slot.last`. A t outside the valid range throws a RangeError naming t,
 * after the knots are re-checked in case they changed.
 */
function locate(slot: Slot, knots: readonly number[], t: number): Float64Array {
  const order = slot.order;
  const n = slot.n;
  if (!(t >= (slot.snapshot[order - 1] as number) && t <= (slot.snapshot[n] as number))) {
    refresh(slot, knots);
    assertInRange(t, 't', slot.snapshot[order - 1] as number, slot.snapshot[n] as number);
  }
  const K = slot.snapshot;
  const s = spanOf(order, K, t); // K is the checked copy of the knots, n + k long
  const pieces = slot.pieces;
  let e = s - order + 1;
  if (e >= pieces.length) e %= pieces.length;
  const P = pieces[e] as Float64Array;
  if (P[TAG] !== s) {
    const a = K[s] as number;
    const h = (K[s + 1] as number) - a;
    P[TAG] = s;
    P[START] = a;
    P[END] = K[s + 1] as number;
    const inverse = 1 / h;
    P[INVERSE] = Number.isFinite(inverse) ? inverse : 0;
    P[LENGTH] = h;
    const from = s - slot.below;
    for (let i = 0; i < slot.window; i++) P[WINDOW + i] = K[from + i] as number;
    buildBasis(K, order, s, P, slot.basisAt);
    P[slot.controlsAt] = Number.NaN; // no control points yet
  }
  slot.last = P;
  return P;
}

/** Re-checks the knots in full and empties the slot if any value or the length changed since they were copied. */
function refresh(slot: Slot, knots: readonly number[]): void {
  const K = slot.snapshot;
  let changed = knots.length !== K.length;
  for (let i = 0; i < K.length && !changed; i++) if (knots[i] !== K[i]) changed = true;
  if (changed) admit(slot, knots, slot.order, slot.n, slot.dimension);
}

/**
 * Writes the power-basis coefficients of the k B-splines on span s into `into` from `at` (k·k
 * numbers, row j for b_(s−p+j)): the recurrence of `fillRow` in bspline.ts with t = t_s + u·h,
 * so each weight (t − t_i)/(t_(i+m−1) − t_i) is the linear polynomial
 * ((t_s − t_i) + h·u)/(t_(i+m−1) − t_i). Inside the triangle every knot difference is at least
 * h > 0; the terms the recurrence drops as 0/0 all lie outside it.
 */
export function buildBasis(K: Float64Array, k: number, s: number, into: Float64Array, at: number): void {
  if (work.length < k * k) work = new Float64Array(k * k * 2);
  const W = work; // W[c·k + r]: coefficient of u^r in the c-th B-spline of the current level
  W.fill(0, 0, k * k);
  W[0] = 1;
  const a = K[s] as number;
  const h = (K[s + 1] as number) - a;
  for (let m = 2; m <= k; m++) {
    // Level m from level m − 1, walking down so that rows c − 1 and c still hold level m − 1.
    for (let c = m - 1; c >= 0; c--) {
      const j = s - m + 1 + c; // this cell is b_(j,m); its parents are rows c − 1 and c
      let l0 = 0;
      let l1 = 0;
      let r0 = 0;
      let r1 = 0;
      if (c >= 1) {
        const den = (K[j + m - 1] as number) - (K[j] as number);
        l0 = (a - (K[j] as number)) / den;
        l1 = h / den;
      }
      if (c <= m - 2) {
        const den = (K[j + m] as number) - (K[j + 1] as number);
        r0 = ((K[j + m] as number) - a) / den;
        r1 = -h / den;
      }
      const row = c * k;
      const left = row - k; // row c − 1, read only when c ≥ 1
      for (let r = m - 1; r >= 0; r--) {
        let v = 0;
        if (c >= 1) v = l0 * (W[left + r] as number) + (r > 0 ? l1 * (W[left + r - 1] as number) : 0);
        if (c <= m - 2) v += r0 * (W[row + r] as number) + (r > 0 ? r1 * (W[row + r - 1] as number) : 0);
        W[row + r] = v;
      }
    }
  }
  into.set(W.subarray(0, k * k), at);
}

/** True when the knot array has its checked length and the knots the piece was made from are unchanged. */
function knotsUnchanged(slot: Slot, P: Float64Array, knots: readonly number[]): boolean {
  if (knots.length !== slot.snapshot.length) return false;
  const from = ((P[TAG] as number) | 0) - slot.below;
  // The window is 2p knots (2 at order 1), so always even: two per round halves the loop's overhead.
  for (let i = 0, end = slot.window; i < end; i += 2) if (knots[from + i] !== P[WINDOW + i] || knots[from + i + 1] !== P[WINDOW + i + 1]) return false;
  return true;
}

/**
 * The point on piece P at t for a quadratic or cubic (see the module notes), into `out` or a
 * new array; undefined when anything is off — t not on P, a knot changed, a point missing or
 * of another dimension than the slot's (points[0] included, as the full check requires), or a
 * non-finite result — for the caller to sort out. The knot and coefficient offsets are
 * constants: 4 or 6 window knots from 5, then the basis.
 */
function quadraticOrCubic(slot: Slot, P: Float64Array, points: readonly Point[], knots: readonly number[], t: number, out: number[] | undefined): number[] | undefined {
  if (!(t >= (P[START] as number) && t < (P[END] as number))) return undefined;
  const inverse = P[INVERSE] as number;
  if (inverse === 0) return undefined; // an interval too narrow for its inverse: the general path divides
  const d = slot.dimension;
  const s = (P[TAG] as number) | 0;
  const p0 = points[0];
  let a: Point | undefined;
  let b: Point | undefined;
  let c: Point | undefined;
  let e: Point | undefined;
  let w0: number;
  let w1: number;
  let w2: number;
  let w3: number;
  const u = (t - (P[START] as number)) * inverse;
  const u2 = u * u;
  if (slot.order === 4) {
    const g = s - 2;
    if (knots.length !== slot.snapshot.length || knots[g] !== P[5] || knots[g + 1] !== P[6] || knots[g + 2] !== P[7] || knots[g + 3] !== P[8] || knots[g + 4] !== P[9] || knots[g + 5] !== P[10]) return undefined;
    a = points[s - 3];
    b = points[s - 2];
    c = points[s - 1];
    e = points[s];
    const u3 = u2 * u;
    w0 = (P[11] as number) + (P[12] as number) * u + ((P[13] as number) * u2 + (P[14] as number) * u3);
    w1 = (P[15] as number) + (P[16] as number) * u + ((P[17] as number) * u2 + (P[18] as number) * u3);
    w2 = (P[19] as number) + (P[20] as number) * u + ((P[21] as number) * u2 + (P[22] as number) * u3);
    w3 = (P[23] as number) + (P[24] as number) * u + ((P[25] as number) * u2 + (P[26] as number) * u3);
  } else {
    const g = s - 1;
    if (knots.length !== slot.snapshot.length || knots[g] !== P[5] || knots[g + 1] !== P[6] || knots[g + 2] !== P[7] || knots[g + 3] !== P[8]) return undefined;
    a = points[s - 2];
    b = points[s - 1];
    c = points[s];
    e = a; // weight 0
    w0 = (P[9] as number) + (P[10] as number) * u + (P[11] as number) * u2;
    w1 = (P[12] as number) + (P[13] as number) * u + (P[14] as number) * u2;
    w2 = (P[15] as number) + (P[16] as number) * u + (P[17] as number) * u2;
    w3 = 0;
  }
  if (p0 == null || a == null || b == null || c == null || e == null) return undefined;
  if (p0.length !== d || a.length !== d || b.length !== d || c.length !== d || e.length !== d) return undefined;
  // Sums in pairs: two short dependency chains instead of one long one. x − x is NaN exactly
  // when x is not finite.
  if (d === 3) {
    const x = w0 * (a[0] as number) + w1 * (b[0] as number) + (w2 * (c[0] as number) + w3 * (e[0] as number));
    const y = w0 * (a[1] as number) + w1 * (b[1] as number) + (w2 * (c[1] as number) + w3 * (e[1] as number));
    const z = w0 * (a[2] as number) + w1 * (b[2] as number) + (w2 * (c[2] as number) + w3 * (e[2] as number));
    if (!(x - x + (y - y) + (z - z) === 0)) return undefined;
    if (out === undefined) return [x, y, z]; // a literal of doubles is created packed
    out[0] = x;
    out[1] = y;
    out[2] = z;
    return out;
  }
  if (d === 2) {
    const x = w0 * (a[0] as number) + w1 * (b[0] as number) + (w2 * (c[0] as number) + w3 * (e[0] as number));
    const y = w0 * (a[1] as number) + w1 * (b[1] as number) + (w2 * (c[1] as number) + w3 * (e[1] as number));
    if (!(x - x + (y - y) === 0)) return undefined;
    if (out === undefined) return [x, y];
    out[0] = x;
    out[1] = y;
    return out;
  }
  let check = 0;
  for (let i = 0; i < d; i++) {
    const v = w0 * (a[i] as number) + w1 * (b[i] as number) + (w2 * (c[i] as number) + w3 * (e[i] as number));
    R[i] = v;
    check += v - v;
  }
  return check === 0 ? copyOut(d, out) : undefined;
}

/**
 * The point on piece P at t for any order (see pieceAt for when the cached coefficients are
 * used); undefined when anything is off, as for `quadraticOrCubic`.
 */
function general(slot: Slot, P: Float64Array, points: readonly Point[], knots: readonly number[], t: number, out: number[] | undefined): number[] | undefined {
  if (!(t >= (P[START] as number) && t < (P[END] as number)) || !knotsUnchanged(slot, P, knots)) return undefined;
  const d = slot.dimension;
  const p0 = points[0];
  if (p0 == null || p0.length !== d) return undefined;
  const inverse = P[INVERSE] as number;
  const offset = t - (P[START] as number);
  const u = inverse !== 0 ? offset * inverse : offset / (P[LENGTH] as number);
  return pieceAt(slot, P, points, u, out);
}

/**
 * The point at u on piece P. While the control points are those the coefficients were made
 * from, one Horner evaluation of the coefficients (p multiply-adds per coordinate). When they
 * changed (a handle being dragged moves a point before nearly every call), building the
 * coefficients would cost k²·d multiply-adds for one use, so the basis values at u are summed
 * against the points directly (k² + k·d) and the coefficients are only marked stale, to be
 * built if the next call finds the same points.
 */
function pieceAt(slot: Slot, P: Float64Array, points: readonly Point[], u: number, out: number[] | undefined): number[] | undefined {
  const d = slot.dimension;
  const coefficients = slot.coefficientsAt;
  if (!controlsUnchanged(slot, P, points)) {
    if (!copyControls(slot, P, points)) return undefined;
    P[coefficients] = Number.NaN; // stale: built on the next call with these points
    return basisSum(slot, P, u) ? copyOut(d, out) : undefined;
  }
  if (Number.isNaN(P[coefficients] as number)) buildCoefficients(slot, P);
  if (horner(P, coefficients, slot.order - 1, d, u)) return copyOut(d, out);
  // Coefficients of points near ±MAX_VALUE can overflow where the point (a convex combination) does not.
  return basisSum(slot, P, u) ? copyOut(d, out) : undefined;
}

/** True when the k control points of P's span are the ones its coefficients were made from. */
function controlsUnchanged(slot: Slot, P: Float64Array, points: readonly Point[]): boolean {
  const k = slot.order;
  const d = slot.dimension;
  let j = ((P[TAG] as number) | 0) - k + 1;
  const end = j + k;
  let o = slot.controlsAt;
  // Scalar comparisons for the common dimensions, a loop for the others.
  if (d === 3) {
    for (; j < end; j++, o += 3) {
      const q = points[j];
      if (q == null || q.length !== 3 || q[0] !== P[o] || q[1] !== P[o + 1] || q[2] !== P[o + 2]) return false;
    }
  } else if (d === 2) {
    for (; j < end; j++, o += 2) {
      const q = points[j];
      if (q == null || q.length !== 2 || q[0] !== P[o] || q[1] !== P[o + 1]) return false;
    }
  } else {
    for (; j < end; j++, o += d) {
      const q = points[j];
      if (q == null || q.length !== d) return false;
      for (let c = 0; c < d; c++) if (q[c] !== P[o + c]) return false;
    }
  }
  return true;
}

/**
 * Copies the k control points of P's span into it; false (and the copy marked absent) when one
 * of them is missing or does not have the slot's dimension.
 */
function copyControls(slot: Slot, P: Float64Array, points: readonly Point[]): boolean {
  const k = slot.order;
  const d = slot.dimension;
  const first = ((P[TAG] as number) | 0) - k + 1;
  const controls = slot.controlsAt;
  for (let j = 0; j < k; j++) {
    const q = points[first + j];
    if (q == null || q.length !== d) {
      P[controls] = Number.NaN;
      return false;
    }
    for (let c = 0; c < d; c++) P[controls + j * d + c] = q[c] as number;
  }
  return true;
}

/** The curve's coefficients a_r = Σ_j B[j][r] · q_j, from the basis and the copied control points. */
function buildCoefficients(slot: Slot, P: Float64Array): void {
  const k = slot.order;
  const d = slot.dimension;
  const B = slot.basisAt;
  const controls = slot.controlsAt;
  const coefficients = slot.coefficientsAt;
  for (let r = 0; r < k; r++) {
    for (let c = 0; c < d; c++) {
      let sum = 0;
      for (let j = 0; j < k; j++) sum += (P[B + j * k + r] as number) * (P[controls + j * d + c] as number);
      P[coefficients + r * d + c] = sum;
    }
  }
}

/**
 * Σ_j b_j(u) q_j into R over the copied control points, each b_j(u) by Horner on its row of
 * the basis; false when a coordinate is not finite.
 */
function basisSum(slot: Slot, P: Float64Array, u: number): boolean {
  const k = slot.order;
  const d = slot.dimension;
  const B = slot.basisAt;
  const controls = slot.controlsAt;
  for (let c = 0; c < d; c++) R[c] = 0;
  for (let j = 0; j < k; j++) {
    const row = B + j * k;
    let b = P[row + k - 1] as number;
    for (let r = k - 2; r >= 0; r--) b = b * u + (P[row + r] as number);
    const q = controls + j * d;
    for (let c = 0; c < d; c++) R[c] = (R[c] as number) + b * (P[q + c] as number);
  }
  let check = 0;
  for (let c = 0; c < d; c++) check += (R[c] as number) - (R[c] as number);
  return check === 0;
}

/**
 * Horner evaluation of the coefficients a_0 … a_p stored from `at`, p multiply-adds per
 * coordinate (the coordinates in scalars for dimensions 2 and 3), into R. False when a
 * coordinate is not finite (x − x is NaN exactly then).
 */
function horner(P: Float64Array, at: number, p: number, d: number, u: number): boolean {
  if (d === 3) {
    let i = at + 3 * p;
    let x = P[i] as number;
    let y = P[i + 1] as number;
    let z = P[i + 2] as number;
    for (i -= 3; i >= at; i -= 3) {
      x = x * u + (P[i] as number);
      y = y * u + (P[i + 1] as number);
      z = z * u + (P[i + 2] as number);
    }
    R[0] = x;
    R[1] = y;
    R[2] = z;
    return x - x + (y - y) + (z - z) === 0;
  }
  if (d === 2) {
    let i = at + 2 * p;
    let x = P[i] as number;
    let y = P[i + 1] as number;
    for (i -= 2; i >= at; i -= 2) {
      x = x * u + (P[i] as number);
      y = y * u + (P[i + 1] as number);
    }
    R[0] = x;
    R[1] = y;
    return x - x + (y - y) === 0;
  }
  let check = 0;
  for (let c = 0; c < d; c++) {
    let i = at + p * d + c;
    let v = P[i] as number;
    for (i -= d; i >= at; i -= d) v = v * u + (P[i] as number);
    R[c] = v;
    check += v - v;
  }
  return check === 0;
}

/** The point in R, as `out` or a new array. */
function copyOut(d: number, out: number[] | undefined): number[] {
  if (out !== undefined) {
    for (let c = 0; c < d; c++) out[c] = R[c] as number;
    return out;
  }
  // A literal of doubles is created packed, which `new Array(d)` filled afterwards is not.
  if (d === 3) return [R[0] as number, R[1] as number, R[2] as number];
  if (d === 2) return [R[0] as number, R[1] as number];
  return Array.from(R.subarray(0, d));
}

/**
 * The curve point at t (see `bsplinePoint` in bspline.ts for the contract). Throws a
 * `RangeError`/`TypeError` naming the parameter for any malformed input it depends on.
 *
 * The happy path — the same knot array and order as last time, t on the piece used last — is
 * a few identity tests and one kernel; everything else (a new curve, another interval, the
 * right end of the valid range, changed knots, bad input) goes through `evaluateSlow`.
 */
export function evaluateBSpline(points: readonly Point[], order: number, knots: readonly number[], t: number, out?: number[]): number[] {
  const slot = current;
  if (slot.knots === knots && slot.order === order && typeof t === 'number' && Array.isArray(points) && points.length === slot.n && (out === undefined || Array.isArray(out))) {
    const P = slot.last;
    const result = order === 4 || order === 3 ? quadraticOrCubic(slot, P, points, knots, t, out) : general(slot, P, points, knots, t, out);
    if (result !== undefined) return result;
  }
  return evaluateSlow(points, order, knots, t, out);
}

/** `evaluateBSpline` when the happy path does not apply: finds or admits the slot and the piece, checks, and evaluates or throws. */
function evaluateSlow(points: readonly Point[], order: number, knots: readonly number[], t: number, out?: number[]): number[] {
  if (out !== undefined && !Array.isArray(out)) throw new TypeError(`out must be an array to write the point into, got ${describeValue(out)}`);
  if (typeof t !== 'number') assertInRange(t, 't', 0, 0); // a string or null must not reach the comparisons
  const n = Array.isArray(points) ? points.length : 0;
  if (n > MAX_SPLINE_POINTS) assertPoints(points, 'points', 1, MAX_SPLINE_POINTS);
  const p0 = n > 0 ? points[0] : undefined;
  const d = p0 != null && typeof p0 === 'object' ? p0.length : 0;
  if (!(d >= 1)) assertPoints(points, 'points'); // throws: not an array, empty, or a bad first point
  if (!Array.isArray(knots)) assertKnots(n, order, knots);
  const slot = slotFor(knots, order, n, d);
  let P = locate(slot, knots, t);
  if (!knotsUnchanged(slot, P, knots)) {
    refresh(slot, knots); // throws for a malformed vector
    P = locate(slot, knots, t);
  }
  // The kernels take t in [START, END) on an interval whose inverse length is finite. The
  // closed right end t = t_n (the limit from the left, u = 1) and intervals too narrow for
  // their inverse go through the cached coefficients instead.
  const direct = (order === 4 || order === 3) && t < (P[END] as number) && P[INVERSE] !== 0;
  const result = direct ? quadraticOrCubic(slot, P, points, knots, t, out) : generalAt(slot, P, points, t, out);
  if (result !== undefined) return result;
  P[slot.controlsAt] = Number.NaN; // rebuild the coefficients next time
  assertPoints(points, 'points'); // names the missing, mis-sized or non-finite point
  throw new RangeError('points produce a non-finite curve point');
}

/** Like `general` for a piece already located and checked, t anywhere on [START, END]. */
function generalAt(slot: Slot, P: Float64Array, points: readonly Point[], t: number, out: number[] | undefined): number[] | undefined {
  const d = slot.dimension;
  const inverse = P[INVERSE] as number;
  const offset = t - (P[START] as number);
  const u = inverse !== 0 ? offset * inverse : offset / (P[LENGTH] as number);
  return pieceAt(slot, P, points, u, out);
}

/**
 * Many points of one curve in one call (see `bsplinePoints` in bspline.ts): the input is checked
 * once, in full, and pieces are reused across calls while the knots (compared in full) and the
 * points they were made from (compared per piece) are unchanged; each point is then one Horner
 * evaluation of the curve's coefficients. Returns the points packed in a Float64Array, d
 * numbers each.
 */
export function evaluateBSplineMany(points: readonly Point[], order: number, knots: readonly number[], ts: ArrayLike<number>, out?: Float64Array): Float64Array {
  const d = assertPoints(points, 'points', 1, MAX_SPLINE_POINTS);
  const n = points.length;
  assertKnots(n, order, knots);
  if (!Array.isArray(ts) && !(ArrayBuffer.isView(ts) && !(ts instanceof DataView))) throw new TypeError(`ts must be an array of parameters, got ${describeValue(ts)}`);
  const count = ts.length;
  if (count > MAX_SAMPLES) throw new RangeError(`ts must hold at most ${MAX_SAMPLES} parameters, got ${count}`);
  if (out !== undefined && !(out instanceof Float64Array && out.length >= count * d)) throw new RangeError(`out must be a Float64Array of at least ${count} × ${d} = ${count * d} numbers`);
  const result = out ?? new Float64Array(count * d);
  const slot = slotFor(knots, order, n, d);
  refresh(slot, knots); // the knots were just checked in full: compare them all with the cached copy
  const K = slot.snapshot;
  const lo = K[order - 1] as number;
  const hi = K[n] as number;
  const p = order - 1;
  const at = slot.coefficientsAt;
  let P: Float64Array = NONE;
  for (let j = 0; j < count; j++) {
    const t = ts[j] as number;
    if (typeof t !== 'number' || !(t >= lo && t <= hi)) assertInRange(t, `ts[${j}]`, lo, hi);
    if (!(t >= (P[START] as number) && t < (P[END] as number))) {
      P = locate(slot, knots, t);
      // The points cannot change during this call, so they are compared only when t changes interval.
      if (!controlsUnchanged(slot, P, points)) {
        copyControls(slot, P, points); // the points were checked: this succeeds
        buildCoefficients(slot, P);
      } else if (Number.isNaN(P[at] as number)) {
        buildCoefficients(slot, P); // stale since a single-point call saw these points first
      }
    }
    const inverse = P[INVERSE] as number;
    const offset = t - (P[START] as number);
    const u = inverse !== 0 ? offset * inverse : offset / (P[LENGTH] as number);
    if (!horner(P, at, p, d, u) && !basisSum(slot, P, u)) {
      P[slot.controlsAt] = Number.NaN;
      throw new RangeError('points produce a non-finite curve point');
    }
    const o = j * d;
    for (let c = 0; c < d; c++) result[o + c] = R[c] as number;
  }
  return result;
}
