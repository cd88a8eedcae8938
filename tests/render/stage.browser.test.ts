import { afterEach, describe, expect, it } from 'vitest';
import { Figure2D } from '../../src/render/figure-2d.ts';
import { Polyline } from '../../src/render/polyline.ts';
import { DEFAULT_CONTEXT_BUDGET, Stage } from '../../src/render/stage.ts';
import { inkedPixelsOf } from '../support/pixels.ts';

const figures: Figure2D[] = [];
afterEach(() => {
  for (const f of figures.splice(0)) f.dispose();
  document.body.replaceChildren();
  Stage.for(document).contextBudget = DEFAULT_CONTEXT_BUDGET;
});

/** Counts drawImage calls on 2D canvases while `run` runs: the copies of the shared pipeline. */
async function countCopies(run: () => Promise<void>): Promise<number> {
  const original = CanvasRenderingContext2D.prototype.drawImage;
  let copies = 0;
  CanvasRenderingContext2D.prototype.drawImage = function (this: CanvasRenderingContext2D, ...args: unknown[]) {
    copies++;
    return (original as (...a: unknown[]) => void).apply(this, args);
  } as typeof original;
  try {
    await run();
  } finally {
    CanvasRenderingContext2D.prototype.drawImage = original;
  }
  return copies;
}

const frame = () => new Promise((r) => requestAnimationFrame(() => r(null)));

async function figureAt(top: number): Promise<Figure2D> {
  const host = document.createElement('div');
  Object.assign(host.style, { position: 'absolute', top: `${top}px`, left: '0', width: '300px', height: '200px' });
  document.body.append(host);
  const figure = new Figure2D({ label: 'test', bounds: [0, 0, 1, 1] });
  host.append(figure.element);
  figure.scene.add(new Polyline({ color: '#000', width: 4 }).setPoints([[0, 0], [1, 1]]));
  figures.push(figure);
  for (let i = 0; i < 3; i++) await frame();
  return figure;
}

/** Whether the figure's own WebGL context was made multisampled. */
function multisampled(canvas: HTMLCanvasElement): boolean | undefined {
  return (canvas.getContext('webgl2') as WebGL2RenderingContext | null)?.getContextAttributes()?.antialias;
}

describe('the stage', () => {
  it('gives a figure a multisampled context unless it asks for none (dense drawings: four times cheaper on software WebGL)', async () => {
    const plain = await figureAt(0);
    const host = document.createElement('div');
    Object.assign(host.style, { position: 'absolute', top: '210px', left: '0', width: '300px', height: '200px' });
    document.body.append(host);
    const dense = new Figure2D({ label: 'dense', bounds: [0, 0, 1, 1], multisample: false });
    figures.push(dense);
    host.append(dense.element);
    dense.scene.add(new Polyline({ color: '#000', width: 4 }).setPoints([[0, 0], [1, 1]]));
    for (let i = 0; i < 3; i++) await frame();
    const stage = Stage.for(document);
    expect([stage.isDirect(plain), stage.isDirect(dense)]).toEqual([true, true]);
    expect(multisampled(plain.canvas)).toBe(true);
    expect(multisampled(dense.canvas)).toBe(false);
    dense.renderNow();
    expect(inkedPixelsOf(dense.canvas).inked).toBeGreaterThan(300);
  });

  it('renders on demand: nothing is drawn while nothing changes', async () => {
    const stage = Stage.for(document);
    await figureAt(0);
    for (let i = 0; i < 5; i++) await frame(); // the first frames measure and draw
    const before = stage.framesRendered;
    for (let i = 0; i < 10; i++) await frame();
    expect(stage.framesRendered).toBe(before);
  });

  it('runs animations only while the figure is on screen', async () => {
    const stage = Stage.for(document);
    const visible = await figureAt(0);
    const hidden = await figureAt(5000); // far below the viewport
    let visibleFrames = 0;
    let hiddenFrames = 0;
    const stopA = visible.animate(() => void visibleFrames++);
    const stopB = hidden.animate(() => void hiddenFrames++);
    for (let i = 0; i < 8; i++) await frame();
    stopA();
    stopB();
    expect(visibleFrames).toBeGreaterThan(3);
    expect(hiddenFrames).toBe(0);
    expect(stage.isVisible(hidden)).toBe(false);
  });

  it('draws a figure straight into its own WebGL canvas while the page has few figures: no copy per frame', async () => {
    const stage = Stage.for(document);
    const f = await figureAt(0);
    expect(stage.isDirect(f)).toBe(true);
    const copies = await countCopies(async () => {
      const stop = f.animate(() => true);
      for (let i = 0; i < 6; i++) await frame();
      stop();
    });
    expect(copies).toBe(0);
    expect(f.canvas.width).toBe(Math.round(300 * f.pixelRatio));
    expect(inkedPixelsOf(f.canvas).inked).toBeGreaterThan(300);
  });

  it('beyond the context budget, figures share one renderer and copy; every figure draws', async () => {
    const stage = Stage.for(document);
    stage.contextBudget = 2;
    const all = [await figureAt(0), await figureAt(210), await figureAt(420), await figureAt(630)];
    expect(all.map((f) => stage.isDirect(f))).toEqual([true, true, false, false]);
    expect(stage.directContexts).toBe(2);
    const copies = await countCopies(async () => {
      for (const f of all) f.invalidate();
      await frame();
    });
    expect(copies).toBe(2); // one per shared figure, none for the direct ones
    for (const [i, f] of all.entries()) {
      f.renderNow();
      expect(inkedPixelsOf(f.canvas).inked, `figure ${i}`).toBeGreaterThan(300);
    }
  });

  it('gives a context back when its figure goes, for the next figure to use', async () => {
    const stage = Stage.for(document);
    stage.contextBudget = 1;
    const first = await figureAt(0);
    const second = await figureAt(210);
    expect([stage.isDirect(first), stage.isDirect(second)]).toEqual([true, false]);
    first.dispose();
    figures.splice(figures.indexOf(first), 1);
    expect(stage.directContexts).toBe(0);
    const third = await figureAt(420);
    expect(stage.isDirect(third)).toBe(true);
    third.renderNow();
    expect(inkedPixelsOf(third.canvas).inked).toBeGreaterThan(300);
  });

  it('copies each figure’s pixels into its own canvas, at the device pixel ratio, when it shares the renderer', async () => {
    Stage.for(document).contextBudget = 0;
    const f = await figureAt(0);
    f.renderNow();
    expect(f.canvas.width).toBe(Math.round(300 * f.pixelRatio));
    expect(inkedPixelsOf(f.canvas).inked).toBeGreaterThan(300);
  });

  it('follows its element when it is resized', async () => {
    const f = await figureAt(0);
    (f.element.parentElement as HTMLElement).style.width = '420px';
    for (let i = 0; i < 3; i++) await frame();
    expect(f.width).toBe(420);
    f.renderNow();
    expect(f.canvas.width).toBe(Math.round(420 * f.pixelRatio));
  });

  it('frees its GPU objects and observers on dispose', async () => {
    const f = await figureAt(0);
    const line = f.scene.children.find((c) => c instanceof Polyline) as Polyline;
    let disposed = false;
    line.geometry.addEventListener('dispose', () => (disposed = true));
    f.dispose();
    figures.pop();
    expect(disposed).toBe(true);
    expect(f.element.isConnected).toBe(false);
  });
});
