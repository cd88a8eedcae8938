/**
 * The flock as the simulation service runs it, in a worker (`flock.worker.ts`) or on the page
 * when no worker can start: a {@link Flock} built from the lesson's settings, stepped in fixed
 * steps, sampled for the plots, and written out as a snapshot the page only has to upload —
 * every boid's shape in world coordinates (`boid-shape.ts`), then positions and velocities (for
 * picking and for the selected boid's drawing), all `Float32`.
 *
 * Pure (no DOM, no three.js): tested in Node.
 *
 * @module
 */

import { Flock, type BoidInspection, type FlockOptions } from '../../src/math/flocking/boids.ts';
import type { SimulationModel } from '../../src/ui/simulation-service.ts';
import { boidFloats, writeBoidVertices } from './boid-shape.ts';
import { presets } from './scenarios.ts';

/** The fixed step of the flock, in seconds (the Step button advances by one). */
export const FLOCK_STEP = 1 / 30;
/** Simulated seconds between samples of the plots. */
export const SAMPLE_EVERY = 0.25;

export interface FlockConfig {
  count: number;
  options: FlockOptions;
  /** A preset whose scripted start places the boids, or null. */
  arrange: string | null;
  /** Keep the boids already flying (a new count), when the dimension and seed allow. */
  keep: boolean;
}

export interface FlockSample {
  time: number;
  polarization: number;
  nearest: number;
  isolated: number;
}

export interface FlockExtra {
  count: number;
  dimensions: 2 | 3;
  /** The boid being inspected and what it perceives (Fig 16.28, left), or null. */
  selected: number;
  inspection: BoidInspection | null;
  /** The latest sample of polarization and spacing. */
  sample: FlockSample | null;
}

/** Where each part of a flock snapshot starts, in floats. */
export function flockLayout(count: number, dimensions: 2 | 3): { vertices: number; positions: number; velocities: number; length: number } {
  const shapes = boidFloats(dimensions) * count;
  return { vertices: 0, positions: shapes, velocities: shapes + dimensions * count, length: shapes + 2 * dimensions * count };
}

export class FlockModel implements SimulationModel<FlockConfig, FlockOptions, FlockExtra> {
  flock: Flock | null = null;
  private selected = -1;
  private sample: FlockSample | null = null;
  private sinceSample = 0;

  get time(): number {
    return this.flock?.time ?? 0;
  }

  reset(config: FlockConfig): void {
    const next = new Flock(config.count, config.options);
    const old = this.flock;
    if (config.keep && old && old.dimensions === next.dimensions && old.options.seed === next.options.seed) {
      const n = Math.min(old.count, next.count) * next.dimensions;
      next.positions.set(old.positions.subarray(0, n));
      next.velocities.set(old.velocities.subarray(0, n));
      next.time = old.time;
      intoBox(next);
    }
    if (config.arrange) presets.find((p) => p.id === config.arrange)?.arrange?.(next);
    this.flock = next;
    this.takeSample();
  }

  setOptions(options: FlockOptions): void {
    this.flock?.setOptions(options);
  }

  step(dt: number): void {
    const flock = this.flock;
    if (!flock) return;
    flock.step(dt);
    this.sinceSample += dt;
    if (this.sinceSample >= SAMPLE_EVERY - 1e-9) this.takeSample();
  }

  command(name: string, args: unknown): void {
    if (name === 'select') this.selected = Number(args);
  }

  snapshotLength(): number {
    return this.flock ? flockLayout(this.flock.count, this.flock.dimensions).length : 0;
  }

  snapshot(out: Float32Array): FlockExtra {
    const flock = this.flock;
    if (!flock) return { count: 0, dimensions: 2, selected: -1, inspection: null, sample: null };
    const d = flock.dimensions;
    const layout = flockLayout(flock.count, d);
    writeBoidVertices(out, flock.positions, flock.velocities, flock.count, d, d === 3 ? 0.9 : 1);
    out.set(flock.positions, layout.positions);
    out.set(flock.velocities, layout.velocities);
    const selected = this.selected >= 0 && this.selected < flock.count ? this.selected : -1;
    return { count: flock.count, dimensions: d, selected, inspection: selected >= 0 ? flock.inspect(selected) : null, sample: this.sample };
  }

  private takeSample(): void {
    const flock = this.flock;
    if (!flock) return;
    this.sinceSample = 0;
    const { mean, isolated } = flock.nearestNeighbour();
    this.sample = { time: flock.time, polarization: flock.polarization(), nearest: mean, isolated };
  }
}

/** Brings every boid into the flock's box (after the box shrank): wrapped on a torus, clamped between walls. */
function intoBox(flock: Flock): void {
  const d = flock.dimensions;
  const { size, bounds } = flock.options;
  const p = flock.positions;
  for (let i = 0; i < flock.count; i++) {
    for (let c = 0; c < d; c++) {
      const half = size[c]! / 2;
      const x = p[i * d + c]!;
      p[i * d + c] = bounds === 'wrap' ? x - 2 * half * Math.floor((x + half) / (2 * half)) : Math.min(half, Math.max(-half, x));
    }
  }
}
