import { afterEach, describe, expect, it } from 'vitest';
import { commands, page } from 'vitest/browser';
import '../../lessons/boids/boids.ts';
import type { AnimaBoids } from '../../lessons/boids/boids.ts';
import { InstancedMesh, Mesh, type MeshBasicMaterial } from 'three';
import { Figure2D } from '../../src/render/figure-2d.ts';
import { Polyline } from '../../src/render/polyline.ts';
import { $, $$, cleanup, figureCanvas, handle, inkedPixels, mount, press, settle } from '../support/harness.ts';
import { insetsOver, viewports } from '../support/layout-checks.ts';

afterEach(cleanup);

/** A paused lesson, so that what the test sees does not move under it. */
async function lesson(attributes: Record<string, string> = {}): Promise<AnimaBoids> {
  const { element } = await mount<AnimaBoids>('anima-boids', attributes);
  element.setRunning(false);
  await settle(element);
  return element;
}

/** Clicks the figure at a world point of the 2D view, with the real mouse. */
async function clickWorld(el: AnimaBoids, x: number, y: number): Promise<void> {
  const figure = el.scene.figure as Figure2D;
  const [px, py] = figure.worldToScreen(x, y);
  const rect = figure.element.getBoundingClientRect();
  const at = { x: rect.left + px, y: rect.top + py };
  await commands.mouseDown(at);
  await commands.mouseUp(at);
  await settle(el);
}

function radio(el: AnimaBoids, name: string, label: RegExp): HTMLInputElement {
  const input = $$<HTMLInputElement>(el, `input[name="${name}"]`).find((i) => label.test(i.parentElement?.textContent ?? ''));
  if (!input) throw new Error(`no ${name} radio matching ${label}`);
  return input;
}

function sliderNamed(el: AnimaBoids, label: string): HTMLElement {
  const slider = $$(el, 'anima-slider').find((s) => s.getAttribute('label') === label);
  if (!slider) throw new Error(`no slider ${label}`);
  return slider;
}

describe('the boids lesson renders', () => {
  it('draws the whole flock as one plain mesh (no instancing: software WebGL pays per instance), each boid at its position', async () => {
    const el = await lesson({ count: '800' });
    expect(el.flock!.count).toBe(800);
    expect(el.scene.boidCount).toBe(800);
    const meshes: Mesh[] = [];
    el.scene.figure!.scene.traverse((o) => {
      if (o instanceof Mesh && o.name === 'flock') meshes.push(o);
    });
    expect(meshes).toHaveLength(1);
    expect(meshes[0]).not.toBeInstanceOf(InstancedMesh);
    const position = meshes[0]!.geometry.getAttribute('position');
    expect(position.count).toBe(800 * 3);
    expect(meshes[0]!.geometry.index!.count).toBe(800 * 3);
    // Boid 517's tip is 0.9 ahead of its position along its velocity.
    const { positions: p, velocities: v } = el.flock!;
    const speed = Math.hypot(v[1034]!, v[1035]!);
    expect(position.getX(517 * 3)).toBeCloseTo(p[1034]! + (0.9 * v[1034]!) / speed, 4);
    expect(position.getY(517 * 3)).toBeCloseTo(p[1035]! + (0.9 * v[1035]!) / speed, 4);
    const pixels = inkedPixels(figureCanvas(el));
    expect(pixels.inked).toBeGreaterThan(pixels.total * 0.02);
    expect(pixels.colours).toBeGreaterThan(4);
  });

  it('draws a flock of more than 2,000 without multisampling (software WebGL pays per sample), and a smaller one with it', async () => {
    const multisampled = (el: AnimaBoids) => (figureCanvas(el).getContext('webgl2') as WebGL2RenderingContext).getContextAttributes()!.antialias;
    const el = await lesson({ count: '2000' });
    expect(multisampled(el)).toBe(true);
    el.count = 2001;
    await settle(el);
    expect(multisampled(el)).toBe(false);
    for (let i = 0; i < 600 && el.scene.boidCount !== 2001; i++) await new Promise((r) => requestAnimationFrame(r));
    el.scene.figure!.renderNow();
    expect(inkedPixels(figureCanvas(el)).inked).toBeGreaterThan(figureCanvas(el).width * figureCanvas(el).height * 0.02);
    el.count = 500;
    await settle(el);
    expect(multisampled(el)).toBe(true);
  });

  it('draws a 3D view with the same flock rules', async () => {
    const el = await lesson({ view: '3d', count: '600' });
    expect(el.flock!.dimensions).toBe(3);
    expect(el.scene.boidCount).toBe(600);
    const pixels = inkedPixels(figureCanvas(el));
    expect(pixels.inked).toBeGreaterThan(pixels.total * 0.02);
  });

  it('flies: Step advances the flock by one step of 1/30 s and the drawing changes', async () => {
    const el = await lesson({ count: '300' });
    const canvas = figureCanvas(el);
    const before = canvas.toDataURL();
    const x = el.flock!.positions[0]!;
    const t = el.flock!.time;
    $$<HTMLButtonElement>(el, 'button').find((b) => b.textContent?.trim() === 'Step')!.click();
    await settle(el);
    expect(el.flock!.positions[0]).not.toBe(x);
    expect(el.flock!.time - t).toBeCloseTo(1 / 30, 12);
    expect(canvas.toDataURL()).not.toBe(before);
  });

  it('Play runs the flock and Pause stops it', async () => {
    const el = await lesson({ count: '200' });
    const play = $$<HTMLButtonElement>(el, 'button').find((b) => b.textContent?.trim() === 'Play')!;
    play.click();
    await settle(el);
    await expect.poll(() => el.flock!.time, { timeout: 15_000, interval: 50 }).toBeGreaterThan(0);
    $$<HTMLButtonElement>(el, 'button').find((b) => b.textContent?.trim() === 'Pause')!.click();
    await settle(el);
    const paused = el.flock!.time;
    await new Promise((r) => setTimeout(r, 200));
    await settle(el);
    expect(el.flock!.time).toBe(paused);
  });
});

describe('placing obstacles and the goal', () => {
  it('a click with the obstacle tool adds an obstacle where the click was', async () => {
    const el = await lesson({ obstacles: '' });
    await clickWorld(el, 10, -5);
    expect(el.obstacles).toHaveLength(1);
    expect(el.obstacles[0]![0]).toBeCloseTo(10, 0);
    expect(el.obstacles[0]![1]).toBeCloseTo(-5, 0);
    expect(el.flock!.options.obstacles).toHaveLength(1);
  });

  it('a click with the goal tool places the goal, which the flock then seeks', async () => {
    const el = await lesson();
    radio(el, 'tool', /Place goal/).click();
    await settle(el);
    await clickWorld(el, -20, 10);
    expect(el.goal[0]![0]).toBeCloseTo(-20, 0);
    expect(el.flock!.options.goal![1]).toBeCloseTo(10, 0);
    expect(handle(el, 'Goal')).toBeTruthy();
  });

  it('by keyboard: Tab to an obstacle handle and move it with the arrow keys', async () => {
    const el = await lesson({ obstacles: '0,0,0,4' });
    await press(handle(el, 'Obstacle 1'), '{Shift>}{ArrowRight}{/Shift}');
    await settle(el);
    expect(el.obstacles[0]![0]).toBeGreaterThan(0);
    expect(el.flock!.options.obstacles[0]!.center[0]).toBe(el.obstacles[0]![0]);
    expect(el.obstacles[0]![3]).toBe(4);
  });

  it('the buttons add and remove obstacles and the goal without a mouse', async () => {
    const el = await lesson({ obstacles: '' });
    $(el, '.add-obstacle').click();
    await settle(el);
    expect(el.obstacles).toEqual([[0, 0, 0, 4]]);
    $$<HTMLButtonElement>(el, 'button').find((b) => /Add a goal/.test(b.textContent ?? ''))!.click();
    await settle(el);
    expect(el.goal).toEqual([[0, 0, 0]]);
  });
});

describe('the selected boid (Fig 16.28)', () => {
  it('shows what it sees and how much of each urge it was granted', async () => {
    const el = await lesson({ count: '500', selected: '3' });
    expect(el.inspection).not.toBeNull();
    const readout = $(el, '.selected-readout').textContent ?? '';
    expect(readout).toContain(`Sees ${el.inspection!.neighbours.length} flockmate`);
    const shares = $$(el, '.urges .share').map((s) => s.textContent?.trim());
    expect(shares).toHaveLength(6);
    for (const share of shares) expect(share).toMatch(/^\d+ %$/);
  });

  it('a click with the select tool picks the boid under the pointer', async () => {
    const el = await lesson({ count: '40', selected: '-1' });
    radio(el, 'tool', /Select boid/).click();
    await settle(el);
    const d = el.flock!.dimensions;
    await clickWorld(el, el.flock!.positions[7 * d]!, el.flock!.positions[7 * d + 1]!);
    expect(el.selected).toBe(7);
  });

  it('the boid can be chosen by number from the keyboard', async () => {
    const el = await lesson({ count: '100' });
    const input = $<HTMLInputElement>(el, 'input.boid-index');
    input.focus();
    input.value = '42';
    input.dispatchEvent(new Event('change'));
    await settle(el);
    expect(el.selected).toBe(42);
  });

  it('narrowing the field of view removes the flockmates behind', async () => {
    const el = await lesson({ count: '2000', selected: '0', fieldofview: '180' });
    const all = el.inspection!.neighbours.length;
    el.fieldofview = 30;
    await settle(el);
    expect(el.inspection!.neighbours.length).toBeLessThan(all);
  });
});

describe('arbitration', () => {
  it('the switch changes how the flock combines urges', async () => {
    const el = await lesson();
    radio(el, 'arbitration', /Weighted sum/).click();
    await settle(el);
    expect(el.arbitration).toBe('weighted');
    expect(el.flock!.options.arbitration).toBe('weighted');
  });

  it('the headwind scenario: weighted boids hang still, prioritized boids fly off', async () => {
    const el = await lesson();
    const select = $<HTMLSelectElement>(el, 'select');
    select.value = 'nowhere';
    select.dispatchEvent(new Event('change'));
    await settle(el);
    radio(el, 'arbitration', /Weighted sum/).click();
    await settle(el);
    el.loadPreset('nowhere');
    await settle(el);
    el.setRunning(false);
    await settle(el);
    const start = el.flock!.positions.slice();
    await el.stepOnce(60);
    expect(Array.from(el.flock!.positions)).toEqual(Array.from(start));
    radio(el, 'arbitration', /Prioritized/).click();
    await settle(el);
    await el.stepOnce(60);
    expect(el.flock!.positions[0]!).toBeGreaterThan(start[0]! + 3);
    expect($(el, '.hint').textContent).toMatch(/cancel/);
  });

  it('the arrows reorder the priorities', async () => {
    const el = await lesson();
    $$<HTMLButtonElement>(el, 'button').find((b) => b.getAttribute('aria-label') === 'Raise Goal (migration)')!.click();
    await settle(el);
    expect(el.priorities).toBe('avoidance separation goal alignment cohesion physics');
    expect(el.flock!.options.priorities[2]).toBe('goal');
  });

  it('sliders set the options of the flock', async () => {
    const el = await lesson();
    const range = sliderNamed(el, 'Neighbour radius').shadowRoot!.querySelector<HTMLInputElement>('input[type=range]')!;
    await press(range, '{ArrowRight}{ArrowRight}');
    await settle(el);
    expect(el.neighborradius).toBeCloseTo(5.2, 9);
    expect(el.flock!.options.neighborRadius).toBeCloseTo(5.2, 9);
  });
});

describe('bad input', () => {
  it('an inconsistent pair of radii is refused with a message, and the flock keeps its settings', async () => {
    const el = await lesson();
    el.separationradius = 9;
    await settle(el);
    const notice = $(el, '.notice[data-key="flock"]').textContent ?? '';
    expect(notice).toMatch(/separationRadius must not exceed neighborRadius/);
    expect(notice).toMatch(/keeps flying with its last good settings/);
    expect(el.flock!.options.separationRadius).toBe(2);
    expect(el.separationradius).toBe(2);
    await el.stepOnce();
    expect(el.flock!.time).toBeGreaterThan(0);
  });

  it('a negative count in the attribute is refused with a message', async () => {
    const el = await lesson({ count: '-5' });
    expect($(el, '.notice[data-key="count"]').textContent).toMatch(/count must be between 0 and 10000, got -5/);
    expect(el.flock!.count).toBe(1500);
  });

  it('a priority list that is not an ordering of the urges is refused', async () => {
    const el = await lesson({ priorities: 'goal goal' });
    expect($(el, '.notice[data-key="flock"]').textContent).toMatch(/priorities must list each of the six urges.*default priorities/);
    expect(el.flock!.options.priorities).toEqual(['avoidance', 'separation', 'alignment', 'goal', 'cohesion', 'physics']);
  });

  it('typed obstacles that do not parse show where the problem is and keep the old ones', async () => {
    const el = await lesson();
    const before = el.obstacles.map((o) => o.slice());
    const input = $<HTMLInputElement>(el, '#obstacles-text');
    input.value = '1,2,3,4 5,6,x,2';
    $<HTMLFormElement>(el, '.text-form').requestSubmit();
    await settle(el);
    expect($(el, '#text-error').textContent).toMatch(/obstacle 2/);
    expect(el.obstacles).toEqual(before);
  });
});

describe('off the main thread, at the pace of real time (issue 21)', () => {
  it('flies the flock in a worker, and says how fast it steps: steps per second and ms per step', { timeout: 120_000 }, async () => {
    const el = await lesson({ count: '10000' });
    expect(el.simulation!.threaded).toBe(true);
    el.setRunning(true);
    await expect.poll(() => $(el, '.pace').textContent ?? '', { timeout: 60_000, interval: 100 }).toMatch(/ms each for 10,000 boids/);
    await settle(el);
    const pace = $(el, '.pace').textContent ?? '';
    expect(pace).toMatch(/(Real time|Behind real time): \d+ steps? .*a second.* \d+(\.\d)? ms each for 10,000 boids, in a worker/);
    expect(el.flock!.time).toBeGreaterThan(0.2);
    el.setRunning(false);
  });

  it('keeps the density when the flock grows, or keeps the world when asked', { timeout: 120_000 }, async () => {
    const el = await lesson({ count: '6000' });
    expect(el.size).toEqual([240, 144]);
    expect(el.flock!.options.size).toEqual([240, 144]);
    const dense = $(el, '.world-readout').textContent;
    el.count = 1500;
    await settle(el);
    expect(el.size).toEqual([120, 72]);
    // The same number of flockmates within reach, so the same work per boid.
    expect($(el, '.world-readout').textContent!.replace(/World [\d ×]+· /, '')).toBe(dense!.replace(/World [\d ×]+· /, ''));
    el.world = 'fixed';
    el.count = 6000;
    await settle(el);
    expect(el.size).toEqual([120, 72]);
    expect($(el, '.world-readout').textContent).toMatch(/about 54\.5 boids within a neighbour radius/); // 6000 / (120 · 72) · π · 5²
  });

  it('gravity and wind act on the body by default; the reference’s ranking is one click away', async () => {
    const el = await lesson();
    expect(el.flock!.options.forces).toBe('external');
    radio(el, 'forces', /ranked as an urge/).click();
    await settle(el);
    expect(el.forces).toBe('ranked');
    expect(el.flock!.options.forces).toBe('ranked');
  });
});

describe('what the selected boid sees, on the torus (issue 16)', () => {
  it('links to flockmates seen through an edge go to their wrapped image, and the wedge stays inside the box', async () => {
    const el = await lesson({ count: '400', neighborradius: '12', fieldofview: '180' });
    // The boid nearest the right edge that sees someone through it.
    const d = 2;
    const p = el.flock!.positions;
    const order = [...Array(400).keys()].sort((a, b) => p[b * d]! - p[a * d]!);
    el.selected = order[0]!;
    await settle(el);
    const [hw, hh] = [60, 36];
    const inside = (q: number[]) => Math.abs(q[0]!) <= hw + 1e-6 && Math.abs(q[1]!) <= hh + 1e-6;
    expect(el.scene.links.length).toBeGreaterThan(0);
    for (const [a, b] of el.scene.links) {
      expect(inside(a!) && inside(b!), `link ${a} → ${b}`).toBe(true);
      // No piece of a link is longer than the radius the boid sees (the old links ran 60+ units across).
      expect(Math.hypot(b![0]! - a![0]!, b![1]! - a![1]!)).toBeLessThanOrEqual(12 + 1e-6);
    }
    expect(el.scene.wedge.length).toBeGreaterThan(1);
    for (const piece of el.scene.wedge) for (const q of piece) expect(inside(q)).toBe(true);
  });
});

describe('one meaning per colour (issue 14)', () => {
  it('the legend names every colour the figure uses, and no two meanings share one', async () => {
    const el = await lesson();
    const items = $$(el, '.legend li').map((li) => li.textContent?.trim());
    expect(items).toEqual(['Boids', 'Selected boid and its acceleration', 'What it sees: field of view, links, flockmates', 'Obstacles', 'Goal']);
    const fills = $$(el, '.legend svg :first-child').map((s) => s.getAttribute('fill'));
    const swatches = $$(el, '.urges .swatch rect').map((r) => r.getAttribute('fill'));
    // The goal is drawn in the goal urge's colour (it is what that urge seeks); every other colour has one meaning.
    expect(fills[4]).toBe(swatches[3]);
    expect(new Set([...fills, ...swatches]).size).toBe(fills.length + swatches.length - 1);
  });
});

describe('a themed page (issue 14)', () => {
  /** The colours the canvas draws the flock and the world's box in, and the legend's swatch for each name. */
  function drawn(el: AnimaBoids): { flock: string; box: string; legend: Record<string, string> } {
    let flock = '';
    let box = '';
    el.scene.figure!.scene.traverse((o) => {
      if (o instanceof Mesh && o.name === 'flock') flock = `#${(o.material as MeshBasicMaterial).color.getHexString()}`;
      // The box is the one line drawn at the back (z = −5, its render order).
      if (o instanceof Polyline && o.renderOrder === -5) box = `#${o.material.color.getHexString()}`;
    });
    const legend = Object.fromEntries($$(el, '.legend li').map((li) => [li.textContent!.trim(), li.querySelector('svg :first-child')!.getAttribute('fill')!]));
    return { flock, box, legend };
  }

  it('draws the flock and the box, and lists the flock and the selected boid, in the theme the host page sets; follows a change of theme', async () => {
    const el = await lesson({ count: '300', style: '--anima-curve: #0369a1; --anima-ink: #334155; --anima-polygon: #a16207' });
    let seen = drawn(el);
    expect([seen.flock, seen.box]).toEqual(['#0369a1', '#a16207']);
    expect(seen.legend['Boids']).toBe('#0369a1');
    expect(seen.legend['Selected boid and its acceleration']).toBe('#334155');
    // The lesson's own meanings keep their colours: no theme can make two urges alike.
    expect(seen.legend['Obstacles']).toBe('#6b4f3a');
    el.style.setProperty('--anima-curve', '#9d174d');
    el.requestUpdate();
    await settle(el);
    seen = drawn(el);
    expect([seen.flock, seen.legend['Boids']]).toEqual(['#9d174d', '#9d174d']);
    expect(el.flock!.count).toBe(300);
  });

  it('without a theme, the workbook’s own colours', async () => {
    const el = await lesson({ count: '300' });
    const seen = drawn(el);
    expect([seen.flock, seen.box, seen.legend['Boids']]).toEqual(['#1d4e89', '#8a94a6', '#1d4e89']);
  });
});

describe('the world box in full view (issue 14: insets never cover the subject)', () => {
  for (const name of ['phone', 'short laptop']) {
    it(`on a ${name} the whole world box is on the canvas and fills most of it, clear of the legend and the view buttons`, async () => {
      const screen = viewports.find((v) => v.name === name)!;
      await page.viewport(screen.width, screen.height);
      try {
        const { element: el } = await mount<AnimaBoids>('anima-boids', {}, { width: screen.width, height: screen.height });
        el.setRunning(false);
        await settle(el);
        const figure = el.scene.figure as Figure2D;
        const rect = figure.element.getBoundingClientRect();
        const [hx, hy] = [el.size[0]! / 2, el.size[1]! / 2];
        const [l, t] = figure.worldToScreen(-hx, hy);
        const [r, b] = figure.worldToScreen(hx, -hy);
        const box = { left: rect.left + l, top: rect.top + t, right: rect.left + r, bottom: rect.top + b };
        expect(box.left).toBeGreaterThanOrEqual(rect.left);
        expect(box.top).toBeGreaterThanOrEqual(rect.top);
        expect(box.right).toBeLessThanOrEqual(rect.right);
        expect(box.bottom).toBeLessThanOrEqual(rect.bottom);
        expect(insetsOver(el, box)).toEqual([]);
        // And the world fills the figure: on a phone a 52vh figure left its lower half empty (a share of 0.49); on
        // a short laptop the figure is wider than the world (it shares the height with the plots under it).
        const share = ((box.right - box.left) * (box.bottom - box.top)) / (rect.width * rect.height);
        expect(share, 'share of the canvas the world box covers').toBeGreaterThanOrEqual(name === 'phone' ? 0.7 : 0.5);
        // Still a legend, naming the five colours: now beside the figure instead of on it.
        expect($$(el, '.legend li')).toHaveLength(5);
      } finally {
        await page.viewport(1280, 900);
      }
    });
  }
});

describe('hostile input (issue 17)', () => {
  it('a 10 MB paste into the obstacles box is refused at once, with a message, and the obstacles stay', async () => {
    const el = await lesson();
    $<HTMLDetailsElement>(el, 'details').open = true;
    const input = $<HTMLInputElement>(el, '#obstacles-text');
    const before = input.value;
    const data = new DataTransfer();
    data.setData('text/plain', '1,2,3,4 '.repeat(1_250_000));
    const paste = new ClipboardEvent('paste', { clipboardData: data, bubbles: true, cancelable: true });
    input.dispatchEvent(paste);
    await el.updateComplete;
    expect(paste.defaultPrevented).toBe(true);
    expect($(el, '#text-error').textContent).toMatch(/10,000,\d{3} characters long; it takes at most 8,064\. Nothing was changed\./);
    expect(input.value).toBe(before);
  });

  it('obstacles and a goal at ±1e308 are refused with the range that keeps the drawing finite', async () => {
    const el = await lesson({ obstacles: '1e308,0,0,4', goal: '-1e308,1e308,0' });
    expect($(el, '.notice[data-key="obstacles"]').textContent).toMatch(/coordinate 1 of obstacle 1 must be between -1000 and 1000, got 1e\+308/);
    expect($(el, '.notice[data-key="goal"]').textContent).toMatch(/must be between -1000 and 1000/);
    expect(el.obstacles).toEqual([[-25, 8, 0, 6], [22, -10, 0, 5]]);
    const pixels = inkedPixels(figureCanvas(el));
    expect(pixels.inked).toBeGreaterThan(pixels.total * 0.02);
  });
});
