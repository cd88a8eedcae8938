/**
 * The flock as the page drives it off the main thread: the same client, service and model the
 * worker runs, connected here through the page fallback of worker-port (Node has no workers).
 */
import { describe, expect, it } from 'vitest';
import { Flock } from '../../src/math/flocking/boids.ts';
import { MAX_BUFFERS } from '../../src/ui/simulation-service.ts';
import { SimulationClient, type Snapshot } from '../../src/ui/simulation-client.ts';
import { openPort } from '../../src/ui/worker-port.ts';
import { writeBoidVertices } from '../../lessons/boids/boid-shape.ts';
import { FLOCK_STEP, flockLayout, type FlockConfig, type FlockExtra } from '../../lessons/boids/flock-model.ts';
import type { FlockOptions } from '../../src/math/flocking/boids.ts';

function client() {
  const seen: Snapshot<FlockExtra>[] = [];
  const buffers = new Set<ArrayBuffer>();
  const c = new SimulationClient<FlockConfig, FlockOptions, FlockExtra>(
    openPort(null, () => import('../../lessons/boids/flock-service.ts').then((m) => m.connect)),
    (s) => {
      buffers.add(s.data.buffer as ArrayBuffer);
      seen.push({ ...s, data: s.data.slice() });
    },
  );
  return { c, seen, buffers };
}

const options: FlockOptions = { size: [60, 40], seed: 5, obstacles: [{ center: [0, 0], radius: 4 }] };

describe('the flock off the main thread', () => {
  it('steps exactly as a flock stepped by hand, in fixed steps of 1/30 s', async () => {
    const { c } = client();
    c.reset({ count: 200, options, arrange: null, keep: false });
    c.step(12);
    await c.settled();
    const reference = new Flock(200, options);
    for (let k = 0; k < 12; k++) reference.step(FLOCK_STEP);
    const s = c.latest!;
    const layout = flockLayout(200, 2);
    expect(s.time).toBeCloseTo(12 / 30, 12);
    expect(Array.from(s.data.subarray(layout.positions, layout.velocities))).toEqual(Array.from(Float32Array.from(reference.positions)));
    const shapes = new Float32Array(layout.positions);
    writeBoidVertices(shapes, reference.positions, reference.velocities, 200, 2, 1);
    expect(Array.from(s.data.subarray(0, layout.positions))).toEqual(Array.from(shapes));
    c.dispose();
  });

  it('reports the selected boid’s perception and the plots’ samples with each snapshot', async () => {
    const { c } = client();
    c.reset({ count: 300, options, arrange: null, keep: false });
    c.command('select', 7);
    await c.settled();
    const { extra } = c.latest!;
    const reference = new Flock(300, options);
    expect(extra.selected).toBe(7);
    expect(extra.inspection).toEqual(reference.inspect(7));
    expect(extra.sample!.polarization).toBeCloseTo(reference.polarization(), 12);
    c.dispose();
  });

  it('keeps pace with real time while playing and reports steps per second and ms per step', async () => {
    const { c } = client();
    c.reset({ count: 100, options, arrange: null, keep: false });
    c.play(true);
    await new Promise((r) => setTimeout(r, 600));
    await c.settled();
    const { stats, time, playing } = c.latest!;
    expect(playing).toBe(true);
    expect(time).toBeGreaterThan(0.3);
    expect(stats.stepsPerSecond).toBeGreaterThan(10);
    expect(stats.msPerStep).toBeGreaterThan(0);
    c.play(false);
    await c.settled();
    const paused = c.latest!.time;
    await new Promise((r) => setTimeout(r, 150));
    expect(c.latest!.time).toBe(paused);
    c.dispose();
  });

  it('circulates at most three buffers however many snapshots arrive', async () => {
    const { c, buffers, seen } = client();
    c.reset({ count: 50, options, arrange: null, keep: false });
    for (let k = 0; k < 40; k++) c.step(1);
    await c.settled();
    expect(seen.length).toBeGreaterThan(3);
    expect(buffers.size).toBeLessThanOrEqual(MAX_BUFFERS);
    c.dispose();
  });

  it('a new count keeps the boids already flying; a preset places them by its script', async () => {
    const { c } = client();
    c.reset({ count: 100, options, arrange: null, keep: false });
    c.step(3);
    await c.settled();
    const before = c.latest!.data.slice(flockLayout(100, 2).positions, flockLayout(100, 2).velocities);
    c.reset({ count: 150, options, arrange: null, keep: true });
    await c.settled();
    const after = c.latest!.data.subarray(flockLayout(150, 2).positions, flockLayout(150, 2).velocities);
    expect(Array.from(after.subarray(0, 200))).toEqual(Array.from(before));
    c.reset({ count: 10, options: { size: [120, 72], bounds: 'walls', wind: [-25, 0], forces: 'ranked', goal: [50, 0] }, arrange: 'nowhere', keep: false });
    await c.settled();
    const row = c.latest!.data.subarray(flockLayout(10, 2).positions, flockLayout(10, 2).velocities);
    expect(Array.from(row.filter((_, k) => k % 2 === 0))).toEqual([-54, -48, -42, -36, -30, -24, -18, -12, -6, 0]);
    c.dispose();
  });

  it('passes a bad option’s message back instead of failing silently', async () => {
    const errors: string[] = [];
    const c = new SimulationClient<FlockConfig, FlockOptions, FlockExtra>(
      openPort(null, () => import('../../lessons/boids/flock-service.ts').then((m) => m.connect)),
      () => {},
      (message) => errors.push(message),
    );
    c.reset({ count: 10, options, arrange: null, keep: false });
    c.setOptions({ neighborRadius: -1 });
    await c.settled();
    expect(errors).toEqual(['neighborRadius must be greater than 0, got -1']);
    c.dispose();
  });
});
