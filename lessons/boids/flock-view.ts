/**
 * What the page knows of the flock between snapshots: counts, options and views into the
 * latest snapshot's buffer (valid until the next snapshot arrives; see simulation-client.ts).
 *
 * @module
 */

import type { ResolvedFlockOptions } from '../../src/math/flocking/boids.ts';
import type { Snapshot } from '../../src/ui/simulation-client.ts';
import { flockLayout, type FlockExtra } from './flock-model.ts';

export interface FlockView {
  readonly count: number;
  readonly dimensions: 2 | 3;
  /** Simulated seconds. */
  readonly time: number;
  /** The options the flock flies with. */
  readonly options: ResolvedFlockOptions;
  readonly size: readonly number[];
  readonly wrap: boolean;
  readonly maxAcceleration: number;
  /** Every boid's shape in world coordinates (`boid-shape.ts`), ready to upload. */
  readonly vertices: Float32Array;
  readonly positions: Float32Array;
  readonly velocities: Float32Array;
}

export function flockView(snapshot: Snapshot<FlockExtra>, options: ResolvedFlockOptions): FlockView {
  const { count, dimensions } = snapshot.extra;
  const layout = flockLayout(count, dimensions);
  const data = snapshot.data;
  return {
    count,
    dimensions,
    time: snapshot.time,
    options,
    size: options.size,
    wrap: options.bounds === 'wrap',
    maxAcceleration: options.maxAcceleration,
    vertices: data.subarray(layout.vertices, layout.positions),
    positions: data.subarray(layout.positions, layout.velocities),
    velocities: data.subarray(layout.velocities, layout.length),
  };
}
