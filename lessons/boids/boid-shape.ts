/**
 * Every boid's shape in world coordinates, written straight into a `Float32Array`: a slim
 * triangle in 2D, a three-sided pyramid (an arrowhead) in 3D, pointing along the boid's velocity (its x axis), with
 * its side axis horizontal where possible, scaled by `size`, at its position.
 *
 * Why vertices and not one instance matrix a boid: the flock is drawn as one plain mesh, because
 * Chromium's software WebGL (SwiftShader, what a machine without a GPU runs) pays about 23 µs
 * per instance of an instanced draw — 10,000 boids cost 230 ms a frame, against 20 ms for the
 * same triangles in one ordinary draw (measured side by side, issue 21). Pure, so the worker
 * that flies the flock writes them and the page only uploads them.
 *
 * @module
 */

/** A boid's outline in its own frame: x along the heading, y to the side, z up. */
export interface BoidShape {
  /** Vertex coordinates, three a vertex. */
  readonly vertices: Float32Array;
  /** Triangles as vertex indices, three a triangle, counter-clockwise seen from outside. */
  readonly triangles: readonly number[];
}

/**
 * The 3D boid: tip, base centre, then the rim. Three sides, not more: on software WebGL 10,000
 * six-sided cones took 1.1 s a frame and three-sided ones 0.28 s (measured side by side).
 */
const CONE_TIP = 0.8;
const CONE_RADIUS = 0.45;
const CONE_SIDES = 3;

/** The 2D boid: a slim triangle pointing along +x, 1.5 long. */
export const BOID_2D: BoidShape = { vertices: Float32Array.from([0.9, 0, 0, -0.6, 0.42, 0, -0.6, -0.42, 0]), triangles: [0, 1, 2] };

/** The 3D boid: a pyramid with its tip along +x and its base at x = −0.8. */
export const BOID_3D: BoidShape = (() => {
  const v = [CONE_TIP, 0, 0, -CONE_TIP, 0, 0];
  const t: number[] = [];
  for (let k = 0; k < CONE_SIDES; k++) {
    const a = (2 * Math.PI * k) / CONE_SIDES;
    v.push(-CONE_TIP, CONE_RADIUS * Math.cos(a), CONE_RADIUS * Math.sin(a));
    const rim = 2 + k;
    const next = 2 + ((k + 1) % CONE_SIDES);
    t.push(0, rim, next); // a side, facing out and towards the tip
    t.push(1, next, rim); // the base, facing back
  }
  return { vertices: Float32Array.from(v), triangles: t };
})();

export function boidShape(dimensions: 2 | 3): BoidShape {
  return dimensions === 3 ? BOID_3D : BOID_2D;
}

/** Numbers one boid takes in {@link writeBoidVertices}'s output. */
export function boidFloats(dimensions: 2 | 3): number {
  return boidShape(dimensions).vertices.length;
}

/** Writes the shapes of `count` boids from positions and velocities of `dimensions` numbers each. */
export function writeBoidVertices(out: Float32Array, positions: ArrayLike<number>, velocities: ArrayLike<number>, count: number, dimensions: 2 | 3, size: number): void {
  const d = dimensions;
  const p = positions;
  const v = velocities;
  const shape = boidShape(d).vertices;
  const n = shape.length;
  for (let i = 0; i < count; i++) {
    let fx = v[i * d]!, fy = v[i * d + 1]!, fz = d === 3 ? v[i * d + 2]! : 0;
    const l = Math.sqrt(fx * fx + fy * fy + fz * fz);
    if (l > 1e-9) {
      fx /= l;
      fy /= l;
      fz /= l;
    } else {
      fx = 1;
      fy = 0;
      fz = 0;
    }
    // Side axis: perpendicular to the heading in the horizontal plane where possible.
    let sx = -fy, sy = fx;
    let sl = Math.sqrt(sx * sx + sy * sy);
    if (d === 3 && sl < 1e-6) {
      sx = 0;
      sy = 1;
      sl = 1;
    }
    sx /= sl;
    sy /= sl;
    // Up = heading × side (the side axis has no z).
    const ux = -fz * sy, uy = fz * sx, uz = fx * sy - fy * sx;
    const px = p[i * d]!, py = p[i * d + 1]!, pz = d === 3 ? p[i * d + 2]! : 0;
    const o = i * n;
    for (let k = 0; k < n; k += 3) {
      const a = shape[k]! * size, b = shape[k + 1]! * size, c = shape[k + 2]! * size;
      out[o + k] = px + a * fx + b * sx + c * ux;
      out[o + k + 1] = py + a * fy + b * sy + c * uy;
      out[o + k + 2] = pz + a * fz + c * uz;
    }
  }
}
