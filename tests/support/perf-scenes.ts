/**
 * The heavy scenes of issue 21, shared by the browser performance check in `npm test`
 * (tests/lessons/long-tasks.browser.test.ts: counts of long main-thread tasks) and the browser
 * benchmark (tests/bench/scenes.browser-bench.ts: frames per second and main-thread time).
 *
 * Each scene mounts its lesson and brings it to its steady state — mounting, the first draw,
 * shader compilation and the first snapshot are not observed — then {@link observe} watches a
 * window of a few seconds in which the scene does its heavy thing (runs, grows, pastes, drags).
 */
import { commands } from 'vitest/browser';
import '../../lessons/bezier-splines/bezier-splines.ts';
import '../../lessons/bezier/bezier.ts';
import '../../lessons/boids/boids.ts';
import '../../lessons/bspline-uniform/bspline-uniform.ts';
import '../../lessons/cox-de-boor/cox-de-boor.ts';
import '../../lessons/de-casteljau/de-casteljau.ts';
import type { AnimaLife } from '../../lessons/life/life.ts';
import '../../lessons/life/life.ts';
import type { AnimaLsystem } from '../../lessons/lsystem/lsystem.ts';
import '../../lessons/lsystem/lsystem.ts';
import '../../lessons/nurbs/nurbs.ts';
import '../../lessons/particles/particles.ts';
import type { Figure } from '../../src/render/figure.ts';
import type { AnimaLesson } from '../../src/ui/lesson-element.ts';
import { $, $$, handles, mount } from './harness.ts';

/** A scene in its steady state, ready to be watched. */
export interface Running {
  element: AnimaLesson;
  figure: Figure;
  /** The heavy work of the window (a paste, a drag, growth); it returns by `deadline` (performance.now() ms). */
  during?: (deadline: number) => Promise<void>;
  /** How far the simulation has got (generations, simulated seconds, symbols, drag moves). */
  progress(): number;
}

export interface PerfScene {
  name: string;
  /** Figure renders the window must see at least, on a loaded 2-core machine with software WebGL. */
  minRenders: number;
  start(): Promise<Running>;
}

export interface Observation {
  /** Durations of main-thread tasks of 50 ms or more (PerformanceObserver 'longtask'), ms. */
  longTasks: number[];
  /** Frames the figure rendered. */
  renders: number;
  /** Animation frames the page got (requestAnimationFrame callbacks). */
  frames: number;
  /** Length of the window, s. */
  seconds: number;
  /** Main-thread task time in the window (DevTools TaskDuration), ms. */
  mainMs: number;
  /** Progress made in the window (the scene's own unit). */
  progress: number;
}

const nextFrame = () => new Promise<number>((r) => requestAnimationFrame(r));

/** Waits, frame by frame, for a condition (a steady state) — never a fixed time. */
export async function until(condition: () => boolean, what: string, timeout = 60_000): Promise<void> {
  const start = performance.now();
  while (!condition()) {
    if (performance.now() - start > timeout) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 20));
  }
}

/**
 * Waits until the figure has rendered `count` more frames: the first draws (shader compilation,
 * the first uploads of big buffers) belong to mounting, not to the steady state.
 */
export async function rendered(figure: Figure, count: number, what: string): Promise<void> {
  let seen = 0;
  const stop = figure.onRender(() => seen++);
  try {
    await until(() => seen >= count, `${count} frames of ${what}`);
  } finally {
    stop();
  }
}

function figureOf(element: AnimaLesson): Figure {
  const figure = (element as unknown as { scene: { figure: Figure | null } }).scene.figure;
  if (!figure) throw new Error(`<${element.localName}> has no figure`);
  return figure;
}

/** Watches `running` for `ms` milliseconds of its heavy work. */
export async function observe(running: Running, ms: number): Promise<Observation> {
  const longTasks: number[] = [];
  const observer = new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) longTasks.push(entry.duration);
  });
  observer.observe({ type: 'longtask' });
  let renders = 0;
  const stopCounting = running.figure.onRender(() => renders++);
  const main0 = await commands.mainThreadTime();
  const p0 = running.progress();
  const t0 = performance.now();
  const deadline = t0 + ms;
  let frames = 0;
  let counting = true;
  const countFrames = () => {
    if (!counting) return;
    frames++;
    requestAnimationFrame(countFrames);
  };
  requestAnimationFrame(countFrames);
  if (running.during) await running.during(deadline);
  while (performance.now() < deadline) await nextFrame();
  counting = false;
  const seconds = (performance.now() - t0) / 1000;
  const main1 = await commands.mainThreadTime();
  for (const entry of observer.takeRecords()) longTasks.push(entry.duration);
  observer.disconnect();
  stopCounting();
  return { longTasks, renders, frames, seconds, mainMs: (main1 - main0) * 1000, progress: running.progress() - p0 };
}

/** A 400 × 400 soup at 30 % as RLE (about 100,000 characters), from a fixed seed. */
export function soupRLE(size = 400, density = 0.3): string {
  let state = 12345;
  const random = () => ((state = (state * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
  const rows: string[] = [];
  for (let y = 0; y < size; y++) {
    let row = '';
    for (let x = 0; x < size; x++) row += random() < density ? 'o' : 'b';
    rows.push(row.replace(/(.)\1*/g, (run) => `${run.length > 1 ? run.length : ''}${run[0]}`));
  }
  return `x = ${size}, y = ${size}, rule = B3/S23\n${rows.join('$')}!`;
}

/** Drags a handle back and forth with the real mouse until `deadline`; counts the moves. */
function dragLesson(tag: string): PerfScene {
  return {
    name: `dragging a handle in ${tag.replace('anima-', '')}`,
    minRenders: 3,
    async start() {
      const { element } = await mount<AnimaLesson>(tag);
      const figure = figureOf(element);
      // One drag before the window: the first one builds what dragging needs (undo, labels).
      const first = handles(element)[1] ?? handles(element)[0];
      if (first) {
        const r = first.getBoundingClientRect();
        const c = { x: r.left + r.width / 2, y: r.top + r.height / 2 };
        await commands.mousePath([c, { x: c.x + 10, y: c.y + 10 }, c], { steps: 2 });
      }
      let moves = 0;
      return {
        element,
        figure,
        progress: () => moves,
        async during(deadline) {
          const handle = handles(element)[1] ?? handles(element)[0];
          if (!handle) throw new Error(`<${tag}> has no handle to drag`);
          const r = handle.getBoundingClientRect();
          const c = { x: r.left + r.width / 2, y: r.top + r.height / 2 };
          const path = [c];
          for (let k = 1; k <= 12; k++) path.push({ x: c.x + 40 * Math.sin(k / 2), y: c.y + 30 * Math.sin(k / 3) });
          path.push(c);
          while (performance.now() < deadline - 300) {
            await commands.mousePath(path, { steps: 2 });
            moves += path.length;
          }
        },
      };
    },
  };
}

export const scenes: PerfScene[] = [
  {
    name: 'Life 2048 × 2048 running',
    minRenders: 3,
    async start() {
      const { element } = await mount<AnimaLife>('anima-life', { width: '2048', height: '2048', topology: 'torus', density: '0.5', cells: 'random', speed: '1000' });
      element.setRunning(true);
      const g0 = element.life.generation;
      await until(() => element.life.generation >= g0 + 5, 'the big world to run');
      await rendered(figureOf(element), 5, 'the big world');
      return { element, figure: figureOf(element), progress: () => element.life.generation };
    },
  },
  {
    name: 'boids, 10,000',
    minRenders: 3,
    async start() {
      const { element } = await mount<AnimaLesson & { flock: { time: number } | null }>('anima-boids', { count: '10000' });
      await until(() => (element.flock?.time ?? 0) > 0.5, 'the flock to fly');
      await rendered(figureOf(element), 5, 'the flock');
      return { element, figure: figureOf(element), progress: () => element.flock?.time ?? 0 };
    },
  },
  {
    name: 'particles, 100,000',
    minRenders: 3,
    async start() {
      const { element } = await mount<AnimaLesson & { system: { time: number; count: number } | null }>('anima-particles', { capacity: '100000', rate: '200000', lifespan: '5' });
      await until(() => (element.system?.count ?? 0) > 50_000, 'the particles to fill up');
      await rendered(figureOf(element), 5, 'the particles');
      return { element, figure: figureOf(element), progress: () => element.system?.time ?? 0 };
    },
  },
  {
    name: 'L-system growing to the symbol cap',
    minRenders: 1,
    async start() {
      const { element } = await mount<AnimaLsystem>('anima-lsystem');
      return {
        element,
        figure: figureOf(element),
        progress: () => element.words.at(-1)?.length ?? 0,
        async during() {
          Object.assign(element, { grammar: 'axiom: F\nangle: 25.7\nF -> F[+F]F[-F]F', steps: 40, shown: 40 });
        },
      };
    },
  },
  {
    name: 'the L-system’s 3D bush turning (1,284 segments and leaves)',
    minRenders: 3,
    async start() {
      const { element } = await mount<AnimaLsystem>('anima-lsystem');
      element.loadPreset('bush-3d');
      await until(() => !element.busy && element.geometry?.leafCount === 1284 && element.scene.pending === 0, 'the bush to be drawn');
      const figure = figureOf(element);
      // A still figure does not redraw: animate it for the warm-up frames (shaders, first uploads).
      const warm = figure.animate(() => true);
      await rendered(figure, 3, 'the bush');
      warm();
      let turns = 0;
      return {
        element,
        figure,
        progress: () => turns,
        async during(deadline) {
          // Turn the bush a little every frame, as a reader dragging it round would.
          figure.animate(() => {
            figure.scene.rotation.y += 0.03;
            turns++;
            return performance.now() < deadline;
          });
        },
      };
    },
  },
  {
    name: 'a 400 × 400 RLE paste into Life',
    minRenders: 1,
    async start() {
      const { element } = await mount<AnimaLife>('anima-life', { width: '2048', height: '2048', topology: 'torus', cells: 'empty' });
      const text = soupRLE();
      $<HTMLElement>(element, 'details.files summary').click();
      await element.updateComplete;
      return {
        element,
        figure: figureOf(element),
        progress: () => element.life.population,
        async during() {
          $<HTMLTextAreaElement>(element, '#pattern-text').value = text;
          const load = $$<HTMLButtonElement>(element, 'button').find((b) => b.textContent?.trim() === 'Load pasted pattern');
          if (!load) throw new Error('no Load pasted pattern button');
          load.click();
          await until(() => element.life.population > 0, 'the pasted soup');
        },
      };
    },
  },
  ...['anima-de-casteljau', 'anima-bezier', 'anima-bezier-splines', 'anima-bspline-uniform', 'anima-cox-de-boor', 'anima-nurbs'].map(dragLesson),
];
