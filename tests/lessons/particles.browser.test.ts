import { afterEach, describe, expect, it } from 'vitest';
import { page } from 'vitest/browser';
import '../../lessons/particles/particles.ts';
import type { AnimaParticles } from '../../lessons/particles/particles.ts';
import type { PresetId } from '../../lessons/particles/state.ts';
import type { Figure2D } from '../../src/render/figure-2d.ts';
import { $, $$, cleanup, drag, figureCanvas, handle, inkedPixels, mount, press, settle } from '../support/harness.ts';
import { insetsOver, viewports } from '../support/layout-checks.ts';
import { frameOf } from '../../lessons/particles/setup.ts';

afterEach(cleanup);

async function lesson(attributes: Record<string, string> = {}): Promise<AnimaParticles> {
  const { element } = await mount<AnimaParticles>('anima-particles', attributes);
  element.setRunning(false);
  await settle(element);
  return element;
}

/** `n` steps of 1/30 s (two fixed steps of 1/60 s each), drawn. */
async function steps(el: AnimaParticles, n: number): Promise<void> {
  await el.stepOnce(2 * n);
}

describe('the particles lesson renders', () => {
  it('draws the particles, the obstacle, the floor and the wind region', async () => {
    const el = await lesson();
    await steps(el, 45);
    await settle(el);
    el.scene.figure!.renderNow();
    const pixels = inkedPixels(figureCanvas(el));
    expect(el.system!.count).toBeGreaterThan(1000);
    expect(pixels.inked).toBeGreaterThan(pixels.total * 0.05);
    expect(pixels.colours).toBeGreaterThan(6);
  });

  it('shows the live particle count', async () => {
    const el = await lesson();
    await steps(el, 30);
    await settle(el);
    expect($(el, '.count').textContent).toBe(el.system!.count.toLocaleString('en'));
  });

  it('runs 100,000 particles and never more than the pool holds', async () => {
    const el = await lesson({ capacity: '100000', rate: '200000', lifespan: '5' });
    await steps(el, 20);
    await settle(el);
    expect(el.system!.count).toBe(100_000);
    expect(el.system!.dropped).toBeGreaterThan(0);
    // Soft dots by the hundred thousand: drawn without multisampling (four times cheaper on software WebGL).
    expect((figureCanvas(el).getContext('webgl2') as WebGL2RenderingContext).getContextAttributes()!.antialias).toBe(false);
    expect($(el, '.readout').textContent).toMatch(/100,000 of 100,000/);
    expect($(el, '.warn').textContent).toMatch(/births refused/);
  });

  it('Play runs the simulation by itself and Pause stops it', async () => {
    const el = await lesson();
    $$<HTMLButtonElement>(el, 'button').find((b) => b.textContent?.trim() === 'Play')!.click();
    await settle(el);
    await expect.poll(() => el.system!.time, { timeout: 15_000, interval: 50 }).toBeGreaterThan(0);
    el.setRunning(false);
    await settle(el);
    const t = el.system!.time;
    await new Promise((r) => setTimeout(r, 200));
    await settle(el);
    expect(el.system!.time).toBe(t);
  });
});

describe('scenes', () => {
  it('the scene menu loads the fountain, fireworks and smoke', async () => {
    const el = await lesson();
    const select = $<HTMLSelectElement>(el, 'select');
    for (const id of ['fountain', 'fireworks', 'smoke']) {
      select.value = id;
      select.dispatchEvent(new Event('change'));
      await settle(el);
      expect(el.preset).toBe(id);
      el.setRunning(false);
      await steps(el, 30);
      expect(el.system!.count).toBeGreaterThan(0);
    }
  });

  it('fireworks go off in bursts of many particles at once', async () => {
    const el = await lesson({ preset: 'fireworks', emitter: '0,4', spread: '180', rate: '6000' });
    await el.stepOnce(2);
    expect(el.system!.count).toBeGreaterThan(1000);
    expect(el.system!.options.emitter.rate).toBe(0);
  });
});

describe('moving things in the scene', () => {
  it('dragging the emitter moves it', async () => {
    const el = await lesson();
    const before = el.emitter[0]!.slice();
    await drag(handle(el, 'Emitter'), 60, -30);
    await settle(el);
    expect(el.emitter[0]![0]).toBeGreaterThan(before[0]! + 0.5);
    expect(el.system!.options.emitter.position[0]).toBe(el.emitter[0]![0]);
  });

  it('by keyboard: the arrow keys move the obstacle, and the Aim handle turns the emitter', async () => {
    const el = await lesson();
    const x = el.obstacle[0]![0]!;
    await press(handle(el, 'Obstacle'), '{Shift>}{ArrowLeft}{/Shift}');
    await settle(el);
    expect(el.obstacle[0]![0]).toBeLessThan(x);
    const direction = el.direction;
    await press(handle(el, 'Aim'), '{Shift>}{ArrowUp}{ArrowUp}{ArrowUp}{/Shift}');
    await settle(el);
    expect(el.direction).toBeGreaterThan(direction);
  });

  it('sliders change the emitter', async () => {
    const el = await lesson();
    const slider = $$(el, 'anima-slider').find((s) => s.getAttribute('label') === 'Cone half-angle')!;
    await press(slider.shadowRoot!.querySelector<HTMLInputElement>('input[type=range]')!, '{ArrowRight}');
    await settle(el);
    expect(el.spread).toBe(9);
    expect(el.system!.options.emitter.spread).toBeCloseTo((9 * Math.PI) / 180, 12);
  });
});

describe('bad input', () => {
  it('a lifespan variation beyond the lifespan is refused with a message and the run goes on', async () => {
    const el = await lesson();
    await steps(el, 10);
    const count = el.system!.count;
    el.lifespanvariation = 10;
    await settle(el);
    expect($(el, '.notice[data-key="system"]').textContent).toMatch(/emitter.lifespanVariation must be in \[0, 3.5\].*last good settings/);
    expect(el.lifespanvariation).toBe(0.8);
    expect(el.system!.count).toBe(count);
    await steps(el, 1);
    expect(el.system!.time).toBeGreaterThan(10 / 30);
  });

  it('a pool larger than 100,000 in the attribute is refused', async () => {
    const el = await lesson({ capacity: '200000' });
    expect($(el, '.notice[data-key="capacity"]').textContent).toMatch(/capacity must be between 0 and 100000, got 200000/);
    expect(el.system!.capacity).toBe(40_000);
  });

  it('an inconsistent attribute on first load falls back on the default and says so', async () => {
    const el = await lesson({ lifespan: '1', lifespanvariation: '3' });
    expect($(el, '.notice[data-key="system"]').textContent).toMatch(/lifespanVariation.*default/);
    expect(el.system).not.toBeNull();
  });
});

describe('off the main thread (issue 21)', () => {
  it('runs 100,000 particles in a worker and says how fast it steps', { timeout: 120_000 }, async () => {
    const el = await lesson({ capacity: '100000', rate: '60000', lifespan: '3' });
    expect(el.simulation!.threaded).toBe(true);
    el.setRunning(true);
    await expect.poll(() => el.system!.count, { timeout: 60_000, interval: 100 }).toBeGreaterThan(20_000);
    await settle(el);
    expect($(el, '.pace').textContent).toMatch(/(Real time|Behind real time): \d+ steps? .*a second.* \d+(\.\d)? ms each for [\d,]+ particles, in a worker/);
    el.setRunning(false);
  });
});

describe('readouts and presets (issue 16)', () => {
  it('says how many are born per second from the first steps, not 0 for the first second', async () => {
    const el = await lesson({ ratevariation: '0' });
    await steps(el, 10);
    const born = Number(/born ([\d,]+) per second/.exec($(el, '.readout').textContent ?? '')![1]!.replace(/,/g, ''));
    expect(born).toBeGreaterThan(2300);
    expect(born).toBeLessThan(2700);
  });

  it('fireworks show no Aim that does nothing; their burst centre moves the show', async () => {
    const el = await lesson();
    el.loadPreset('fireworks');
    await settle(el);
    const names = $$(el, '.anima-handle').map((h) => h.getAttribute('aria-label') ?? '');
    expect(names.some((n) => n.startsWith('Aim'))).toBe(false);
    expect(names.some((n) => n.startsWith('Burst centre at'))).toBe(true);
    await press(handle(el, 'Burst centre'), '{Shift>}{ArrowDown}{ArrowDown}{/Shift}');
    await settle(el);
    expect(el.emitter[0]![1]).toBeLessThan(4);
  });

  it('more than one attractor can be placed, each with a handle, all pulling', async () => {
    const el = await lesson();
    $(el, '.add-attractor').click();
    await settle(el);
    $(el, '.add-attractor').click();
    await settle(el);
    expect(el.attractor).toHaveLength(2);
    expect(el.system!.options.attractors).toHaveLength(2);
    expect(handle(el, 'Attractor 1')).toBeTruthy();
    expect(handle(el, 'Attractor 2')).toBeTruthy();
  });
});

describe('hostile input (issue 17)', () => {
  it('an obstacle at ±1e308 is refused with the range that keeps the drawing finite, and the figure stays drawn', async () => {
    const el = await lesson({ obstacle: '1e308,-1e308,1' });
    expect($(el, '.notice[data-key="obstacle"]').textContent).toMatch(/coordinate 1 of obstacle 1 must be between -1000 and 1000, got 1e\+308/);
    expect(el.obstacle).toEqual([[-1.5, 1.2, 1.6]]);
    await steps(el, 20);
    const pixels = inkedPixels(figureCanvas(el));
    expect(pixels.inked).toBeGreaterThan(pixels.total * 0.02);
  });
});

describe('each scene fills its figure (issue 14: no half-empty ground)', () => {
  /**
   * Where the live particles are drawn, in CSS px of the canvas: the box from the 1st to the
   * 99th percentile of their x and of their y (a stray spark does not count), and the share of
   * them drawn inside the canvas at all.
   */
  function spread(el: AnimaParticles): { box: [number, number, number, number]; inside: number } {
    const figure = el.scene.figure as Figure2D;
    const { data, count } = el.particles!;
    const xs: number[] = [];
    const ys: number[] = [];
    let inside = 0;
    for (let i = 0; i < count; i++) {
      const [x, y] = figure.worldToScreen(data[3 * i]!, data[3 * i + 1]!);
      xs.push(x);
      ys.push(y);
      if (x >= 0 && x <= figure.width && y >= 0 && y <= figure.height) inside++;
    }
    const at = (v: number[], p: number) => v.sort((a, b) => a - b)[Math.floor(p * (v.length - 1))]!;
    return { box: [at(xs, 0.01), at(ys, 0.01), at(xs, 0.99), at(ys, 0.99)], inside: inside / count };
  }

  // After 10 simulated seconds every scene is in its steady state (the smoke has reached the wind and bent over).
  const STEPS = 600;
  // Fig 16.29's spray leaves its view on purpose (to the right, over the wind); the three effects are framed whole.
  const whole: PresetId[] = ['fountain', 'fireworks', 'smoke'];
  for (const name of ['phone', 'short laptop']) {
    it(`on a ${name}, the particles of every scene cover at least a third of the canvas (the box of 98 % of them), the effects are not cut off (99.5 % of them on it), and nothing covers their flight`, { timeout: 120_000 }, async () => {
      const screen = viewports.find((v) => v.name === name)!;
      await page.viewport(screen.width, screen.height);
      try {
        const { element: el } = await mount<AnimaParticles>('anima-particles', {}, { width: screen.width, height: screen.height });
        el.setRunning(false);
        for (const id of ['fig', 'fountain', 'fireworks', 'smoke'] as const) {
          el.loadPreset(id);
          await settle(el);
          await el.stepOnce(STEPS);
          await settle(el);
          const figure = el.scene.figure as Figure2D;
          const { box, inside } = spread(el);
          const [w, h] = [figure.width, figure.height];
          const covered = ((Math.min(w, box[2]) - Math.max(0, box[0])) / w) * ((Math.min(h, box[3]) - Math.max(0, box[1])) / h);
          expect.soft(covered, `${id}: the particles' box ${box.map((v) => v.toFixed(0)).join(', ')} on a ${w.toFixed(0)} × ${h.toFixed(0)} canvas`).toBeGreaterThanOrEqual(1 / 3);
          if (whole.includes(id)) expect.soft(inside, `${id}: share of particles on the canvas`).toBeGreaterThanOrEqual(0.995);
          // Above the floor, where the particles fly, nothing covers the figure (the view buttons sit on the ground below it).
          const [x0, , x1, y1] = frameOf(id);
          const rect = figure.element.getBoundingClientRect();
          const [l, t] = figure.worldToScreen(x0, y1);
          const [r, b] = figure.worldToScreen(x1, el.floor);
          expect.soft(insetsOver(el, { left: rect.left + Math.max(0, l), top: rect.top + Math.max(0, t), right: rect.left + Math.min(w, r), bottom: rect.top + b }), id).toEqual([]);
        }
      } finally {
        await page.viewport(1280, 900);
      }
    });
  }
});
