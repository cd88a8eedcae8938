/**
 * A figure: one drawing surface of a lesson, drawn through the page's {@link Stage}.
 *
 * The figure owns a DOM subtree (a canvas — with a WebGL context of its own while the stage's
 * budget lasts, otherwise a 2D one that receives a copy of the shared renderer's pixels — a layer for
 * text labels placed by three's `CSS2DRenderer`, a layer for draggable handles and a polite
 * live region), a three.js scene and a camera. Subclasses choose the camera: {@link Figure2D}
 * an orthographic one in world units.
 *
 * Size follows the element (ResizeObserver) at the device pixel ratio. Nothing is drawn until
 * something changes: call {@link Figure.invalidate} after editing the scene, or
 * {@link Figure.animate} to get a callback every frame while something moves.
 *
 * @module
 */

import { Camera, Mesh, Object3D, Scene, Texture, WebGLRenderer, type Material } from 'three';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { liveRegion } from './a11y.ts';
import type { LegendEntry } from './color-roles.ts';
import { LabelLayout } from './label-layout.ts';
import { visibleLabelRects, type LabelRect } from './label-rects.ts';
import { Stage, type StageView } from './stage.ts';

/** A box in CSS pixels from a figure's top-left corner. */
export interface ScreenBox {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** A per-frame callback; return `false` to stop. */
export type FrameCallback = (dt: number, time: number) => boolean | void;

export interface FigureOptions {
  /** Accessible description of what the figure shows. */
  label: string;
  /** The stage to draw on (defaults to the document's shared stage). */
  stage?: Stage;
  /**
   * Multisampled edges (MSAA; default true). A figure that draws hundreds of thousands of points
   * or hairlines turns it off: on software WebGL (SwiftShader, a machine without a GPU) it costs
   * about four times as much per primitive — 100,000 points 135 → 37 ms a frame, a million
   * hairlines 1.5 → 0.4 s, measured side by side (issue 21) — while such dense drawings gain
   * little from it. Honoured when the figure has a context of its own (the shared renderer past
   * the stage's budget is multisampled).
   */
  multisample?: boolean;
}

export abstract class Figure implements StageView {
  /** The root element to insert into the page. */
  readonly element: HTMLDivElement;
  /** The canvas that shows the rendered pixels. */
  readonly canvas: HTMLCanvasElement;
  /** Overlay for handles and other interactive DOM placed in figure coordinates. */
  readonly overlay: HTMLDivElement;
  /** Keeps the figure's labels off each other, the handles, the toolbar and the edge (label-layout.ts); handle layers report their buttons to it. */
  readonly labelLayout: LabelLayout;
  readonly scene = new Scene();
  abstract readonly camera: Camera;
  /** CSS pixels. */
  width = 0;
  height = 0;
  /** Device pixels per CSS pixel. */
  pixelRatio = 1;

  protected readonly stage: Stage;
  /** The figure's own renderer, drawing straight into {@link canvas}; null when it shares the stage's. */
  private readonly ownRenderer: WebGLRenderer | null;
  private readonly context2d: CanvasRenderingContext2D | null;
  private readonly labelRenderer: CSS2DRenderer;
  private readonly live: HTMLDivElement;
  private readonly resizeObserver: ResizeObserver;
  private readonly animations = new Set<FrameCallback>();
  private readonly renderListeners = new Set<() => void>();
  private readonly beforeRenderListeners = new Set<() => void>();
  private readonly resizeListeners = new Set<() => void>();
  private readonly visibilityListeners = new Set<(visible: boolean) => void>();
  private disposed = false;
  private toolbar: HTMLDivElement | null = null;
  private toolbarCache: ScreenBox | null = null;
  private legend: HTMLUListElement | null = null;
  private legendCache: ScreenBox | null = null;
  private readonly reserved: ScreenBox[] = [];

  constructor(options: FigureOptions) {
    this.stage = options.stage ?? Stage.for(document);
    this.element = document.createElement('div');
    this.element.className = 'anima-figure';
    this.element.setAttribute('role', 'group');
    this.element.setAttribute('aria-label', options.label);
    Object.assign(this.element.style, { position: 'relative', overflow: 'hidden', width: '100%', height: '100%' });

    this.canvas = document.createElement('canvas');
    this.canvas.className = 'anima-figure-canvas';
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', options.label);
    Object.assign(this.canvas.style, { position: 'absolute', inset: '0', width: '100%', height: '100%', display: 'block' });
    // A context of its own if the stage's budget allows; otherwise a 2D canvas for the copies.
    this.ownRenderer = this.stage.acquireContext(this, this.canvas, { multisample: options.multisample ?? true });
    this.context2d = this.ownRenderer ? null : this.canvas.getContext('2d');

    this.labelRenderer = new CSS2DRenderer();
    const labels = this.labelRenderer.domElement;
    labels.className = 'anima-figure-labels';
    labels.setAttribute('aria-hidden', 'true');
    Object.assign(labels.style, { position: 'absolute', inset: '0', pointerEvents: 'none' });

    this.overlay = document.createElement('div');
    this.overlay.className = 'anima-figure-overlay';
    Object.assign(this.overlay.style, { position: 'absolute', inset: '0', pointerEvents: 'none' });

    this.live = liveRegion();
    this.labelLayout = new LabelLayout(labels);

    this.element.append(this.canvas, labels, this.overlay, this.live);
    this.resizeObserver = new ResizeObserver(() => this.measure());
    this.resizeObserver.observe(this.element);
    this.watchPixelRatio();
    this.stage.register(this);
  }

  /** Re-measures when the device pixel ratio changes (browser zoom, a window moved to another screen). */
  private watchPixelRatio(): void {
    if (this.disposed || typeof matchMedia !== 'function') return;
    const query = matchMedia(`(resolution: ${globalThis.devicePixelRatio || 1}dppx)`);
    // The media query list belongs to the window and outlives the figure: unless the listener
    // goes on dispose, it keeps the figure, its canvas and whatever listens on the canvas (a
    // lesson's scene, so the lesson itself) alive after the element has left the page.
    query.addEventListener(
      'change',
      () => {
        this.measure();
        this.watchPixelRatio();
      },
      { once: true, signal: this.released.signal },
    );
  }

  /** Aborted on dispose: takes off the listeners the figure put on objects that outlive it. */
  private readonly released = new AbortController();

  get animating(): boolean {
    return this.animations.size > 0;
  }

  /** Redraw on the next frame. */
  invalidate(): void {
    if (!this.disposed) this.stage.invalidate(this);
  }

  /** Calls `callback` every frame while the figure is visible, until it returns false or the returned function is called. */
  animate(callback: FrameCallback): () => void {
    this.animations.add(callback);
    this.stage.schedule();
    return () => {
      this.animations.delete(callback);
    };
  }

  /** Runs after every render; handles and overlays use it to follow the camera. */
  onRender(listener: () => void): () => void {
    this.renderListeners.add(listener);
    return () => this.renderListeners.delete(listener);
  }

  /** Whether the figure is on screen now (in the viewport, in a tab that is shown). */
  get visible(): boolean {
    return !this.disposed && this.stage.isVisible(this);
  }

  /**
   * Runs when the figure comes on screen or leaves it, so work that does not go through
   * {@link animate} (a simulation in a worker) can pause while nobody sees it.
   */
  onVisibility(listener: (visible: boolean) => void): () => void {
    this.visibilityListeners.add(listener);
    return () => this.visibilityListeners.delete(listener);
  }

  /** @internal The stage reports visibility changes here. */
  visibilityChanged(visible: boolean): void {
    for (const listener of [...this.visibilityListeners]) listener(visible);
  }

  /** Runs before every render, after the animations; objects that follow the view (clipped arrows) update here. */
  onBeforeRender(listener: () => void): () => void {
    this.beforeRenderListeners.add(listener);
    return () => this.beforeRenderListeners.delete(listener);
  }

  /** Runs after every resize. */
  onResize(listener: () => void): () => void {
    this.resizeListeners.add(listener);
    return () => this.resizeListeners.delete(listener);
  }

  /** Announces a message to screen readers, politely. */
  announce(message: string): void {
    // Re-setting the same text would not be announced again; clear first.
    this.live.textContent = '';
    this.live.textContent = message;
  }

  /**
   * Adds a text label at a position in the scene; update it through the returned object. Its
   * classes say where it would like to be (`above`, `below`, `left`, `right`); the figure's label
   * layout moves it from there when it would cover another label, a handle or the toolbar, or
   * leave the figure.
   */
  addLabel(text: string, className = 'anima-label'): CSS2DObject {
    const span = document.createElement('span');
    span.className = className;
    span.textContent = text;
    const label = new CSS2DObject(span);
    this.scene.add(label);
    this.labelLayout.track(label);
    return label;
  }

  /** The boxes of the text labels the figure shows now, in CSS pixels from its top-left corner (for tests). */
  labelRects(): LabelRect[] {
    return visibleLabelRects(this.element);
  }

  /** Adds the small view toolbar (zoom out, zoom in, fit) in the figure's corner. */
  protected addViewToolbar(buttons: readonly { text: string; label: string; action: () => void }[]): HTMLDivElement {
    const toolbar = document.createElement('div');
    toolbar.className = 'anima-figure-toolbar';
    toolbar.setAttribute('role', 'toolbar');
    toolbar.setAttribute('aria-label', 'View');
    Object.assign(toolbar.style, { position: 'absolute', right: '6px', bottom: '6px', pointerEvents: 'auto' });
    for (const { text, label, action } of buttons) {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = text;
      b.setAttribute('aria-label', label);
      b.title = label;
      b.addEventListener('click', action);
      toolbar.append(b);
    }
    this.overlay.append(toolbar);
    this.toolbar = toolbar;
    this.toolbarCache = null;
    return toolbar;
  }

  /**
   * The view toolbar's box in CSS pixels from the figure's top-left corner, or null when the
   * figure has none (or is not laid out). Labels, tick labels and arrow heads keep clear of it.
   */
  toolbarBox(): ScreenBox | null {
    const toolbar = this.toolbar;
    if (!toolbar || !toolbar.isConnected || this.width === 0) return null;
    if (!this.toolbarCache) {
      const w = toolbar.offsetWidth;
      const h = toolbar.offsetHeight;
      if (w === 0 || h === 0) return null;
      const left = toolbar.offsetLeft;
      const top = toolbar.offsetTop;
      this.toolbarCache = { left, top, right: left + w, bottom: top + h };
    }
    return this.toolbarCache;
  }

  /**
   * Shows a key to the figure's colours in its top-left corner — one line per colour, saying
   * what it marks (see `definePalette` in color-roles.ts) — or removes it when `entries` is
   * empty. Labels and clipped arrows keep clear of it. Screen readers read it as a list.
   */
  setLegend(entries: readonly LegendEntry[]): void {
    if (entries.length === 0) {
      this.legend?.remove();
      this.legend = null;
      this.legendCache = null;
      this.invalidate();
      return;
    }
    let list = this.legend;
    if (!list) {
      list = document.createElement('ul');
      list.className = 'anima-figure-legend';
      list.setAttribute('aria-label', 'Key to the colours');
      Object.assign(list.style, { position: 'absolute', left: '6px', top: '6px', pointerEvents: 'none' });
      this.overlay.append(list);
      this.legend = list;
    }
    while (list.children.length > entries.length) list.lastElementChild?.remove();
    entries.forEach((entry, i) => {
      let item = list.children[i] as HTMLLIElement | undefined;
      if (!item) {
        item = document.createElement('li');
        const swatch = document.createElement('span');
        swatch.className = 'anima-legend-swatch';
        swatch.setAttribute('aria-hidden', 'true');
        item.append(swatch, document.createTextNode(''));
        list.append(item);
      }
      (item.firstChild as HTMLSpanElement).style.background = entry.color;
      if (item.lastChild!.textContent !== entry.label) item.lastChild!.textContent = entry.label;
    });
    this.legendCache = null;
    this.invalidate();
  }

  /** The legend's box in CSS pixels from the figure's top-left corner, or null when there is none. */
  legendBox(): ScreenBox | null {
    const list = this.legend;
    if (!list || !list.isConnected || this.width === 0) return null;
    if (!this.legendCache) {
      if (list.offsetWidth === 0) return null;
      this.legendCache = { left: list.offsetLeft, top: list.offsetTop, right: list.offsetLeft + list.offsetWidth, bottom: list.offsetTop + list.offsetHeight };
    }
    return this.legendCache;
  }

  /** What labels and arrow heads keep clear of: the view toolbar and the legend. */
  reservedBoxes(): readonly ScreenBox[] {
    this.reserved.length = 0;
    const toolbar = this.toolbarBox();
    const legend = this.legendBox();
    if (toolbar) this.reserved.push(toolbar);
    if (legend) this.reserved.push(legend);
    return this.reserved;
  }

  /** Renders now, visible or not (tests, screenshots), instead of waiting for the next frame. */
  renderNow(): void {
    this.stage.renderNow(this);
  }

  /** Updates the camera after a resize; subclasses keep their view. */
  protected abstract updateCamera(): void;

  /** Hook for subclasses: runs every rendered frame, after animations and before drawing. */
  protected beforeRender(_dt: number, _time: number): void {}

  renderFrame(renderer: WebGLRenderer, time: number, dt: number): void {
    if (this.disposed) return;
    for (const callback of [...this.animations]) {
      if (callback(dt, time) === false) this.animations.delete(callback);
    }
    if (this.width === 0 || this.height === 0) this.measure();
    const w = Math.max(1, Math.round(this.width * this.pixelRatio));
    const h = Math.max(1, Math.round(this.height * this.pixelRatio));
    this.beforeRender(dt, time);
    for (const listener of this.beforeRenderListeners) listener();
    this.scene.userData.pixelRatio = this.pixelRatio;
    if (renderer === this.ownRenderer) {
      // Straight into the figure's own canvas: nothing to copy.
      if (this.canvas.width !== w || this.canvas.height !== h) renderer.setSize(w, h, false);
      renderer.render(this.scene, this.camera);
    } else {
      this.renderShared(renderer, w, h);
    }
    this.labelRenderer.render(this.scene, this.camera);
    for (const listener of this.renderListeners) listener();
    // After the listeners, which place the handles.
    this.labelLayout.update(this.camera, this.width, this.height, this.reservedBoxes());
  }

  /** Draws with the renderer the figures past the context budget share, and copies the picture into this canvas. */
  private renderShared(renderer: WebGLRenderer, w: number, h: number): void {
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    Stage.ensureSize(renderer, w, h);
    renderer.setViewport(0, 0, w, h);
    renderer.setScissor(0, 0, w, h);
    renderer.setScissorTest(true);
    renderer.render(this.scene, this.camera);
    renderer.setScissorTest(false);
    const ctx = this.context2d;
    if (ctx) {
      const source = renderer.domElement;
      ctx.clearRect(0, 0, w, h);
      // WebGL's viewport origin is bottom-left; the canvas's is top-left.
      ctx.drawImage(source, 0, source.height - h, w, h, 0, 0, w, h);
    }
  }

  /** Reads the element's size and device pixel ratio. */
  measure(): void {
    const rect = this.element.getBoundingClientRect();
    const width = Math.round(rect.width);
    const height = Math.round(rect.height);
    const ratio = Math.min(3, globalThis.devicePixelRatio || 1);
    if (width === this.width && height === this.height && ratio === this.pixelRatio) return;
    this.width = width;
    this.height = height;
    this.pixelRatio = ratio;
    this.labelRenderer.setSize(width, height);
    this.toolbarCache = null;
    this.legendCache = null;
    this.labelLayout.remeasure();
    this.updateCamera();
    for (const listener of this.resizeListeners) listener();
    this.invalidate();
  }

  /** Frees GPU resources and observers; the figure cannot be used afterwards. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.released.abort();
    this.animations.clear();
    this.renderListeners.clear();
    this.beforeRenderListeners.clear();
    this.resizeListeners.clear();
    this.visibilityListeners.clear();
    this.resizeObserver.disconnect();
    this.stage.unregister(this);
    disposeObject(this.scene);
    this.element.remove();
  }
}

/** Disposes every geometry, material and texture under `root`. */
export function disposeObject(root: Object3D): void {
  root.traverse((object) => {
    const mesh = object as Partial<Mesh>;
    mesh.geometry?.dispose();
    const material = mesh.material as Material | Material[] | undefined;
    for (const m of Array.isArray(material) ? material : material ? [material] : []) {
      for (const value of Object.values(m)) if (value instanceof Texture) value.dispose();
      m.dispose();
    }
    if (object instanceof CSS2DObject) object.element.remove();
  });
}
