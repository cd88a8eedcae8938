/**
 * The stage: the WebGL contexts of every figure on a page, within a budget.
 *
 * Browsers cap live WebGL contexts (about 16 in Chromium) and silently drop the oldest when
 * a page asks for more, so a course page with 40 embedded lessons cannot give each figure a
 * context of its own. The stage therefore hands out contexts from a budget
 * ({@link Stage.contextBudget}, 8 by default, half the browser's cap so the host page keeps
 * room for its own): while it lasts, a figure gets a `WebGLRenderer` on its own canvas and
 * draws straight into it. Past the budget, figures share one `WebGLRenderer` on an off-screen
 * canvas: each renders into the bottom-left corner of that canvas through viewport and
 * scissor and then copies the result into its own 2D canvas with `drawImage`. The copy works
 * inside any host page and keeps any number of figures on screen, but it costs a read-back of
 * the frame, most of a figure's CPU time per frame (measured in
 * `tests/bench/figure-pipeline.browser-bench.ts`), so a page with few figures should not pay it.
 *
 * A figure keeps the kind of canvas it was born with (a canvas that has a WebGL context cannot
 * get a 2D one), so the budget is counted at creation: the first figures of a page draw
 * directly, later ones share, and a context given back (a lesson removed) goes to the next
 * figure created.
 *
 * Rendering is on demand: a figure asks for a frame with {@link Stage.invalidate} when its
 * state changes, or registers an animation while something plays. Off-screen figures
 * (IntersectionObserver) and hidden tabs (requestAnimationFrame stops) draw nothing.
 *
 * @module
 */

import { WebGLRenderer } from 'three';
import { watchPrinting } from './print-figures.ts';

/** What the stage needs from a figure. */
export interface StageView {
  /** The element watched for visibility. */
  readonly element: Element;
  /** True while the view wants a frame every display refresh. */
  readonly animating: boolean;
  /** Draws the view with `renderer` — its own context's, or the shared one past the context budget; `dt` is seconds since its last animated frame (clamped). */
  renderFrame(renderer: WebGLRenderer, time: number, dt: number): void;
  /** Called when the context the view draws with (its own or the shared one) was lost and restored: rebuild GPU resources if any are cached. */
  contextRestored?(): void;
  /** Called when the view comes on screen or leaves it (scrolled away, the tab hidden). */
  visibilityChanged?(visible: boolean): void;
}

/** The longest time step handed to an animation, so a tab that was hidden does not jump. */
const MAX_DT = 1 / 15;

/** Figures that get a WebGL context of their own before the rest share one (Chromium allows about 16). */
export const DEFAULT_CONTEXT_BUDGET = 8;

export class Stage {
  private static readonly stages = new WeakMap<Document, Stage>();

  /** The stage for a document, created on first use. */
  static for(doc: Document = document): Stage {
    let stage = Stage.stages.get(doc);
    if (!stage) {
      stage = new Stage(doc);
      Stage.stages.set(doc, stage);
    }
    return stage;
  }

  /**
   * Most figures that draw into a WebGL context of their own; the rest share one and copy
   * (0 makes every figure share, which benchmarks use to compare the two pipelines).
   */
  contextBudget = DEFAULT_CONTEXT_BUDGET;
  /**
   * Whether figures with their own context keep their pixels after the frame is shown, so that
   * tests and screenshots can read them back at any time; it costs a copy in the compositor.
   */
  preserveDrawingBuffer = true;
  private renderer: WebGLRenderer | null = null;
  /** Figures drawing into their own context, and that context. */
  private readonly direct = new Map<StageView, WebGLRenderer>();
  /** Own contexts that were lost and not yet restored. */
  private readonly lostDirect = new Set<StageView>();
  private readonly views = new Set<StageView>();
  private readonly visible = new Set<StageView>();
  private readonly dirty = new Set<StageView>();
  private readonly lastFrame = new Map<StageView, number>();
  private readonly byElement = new Map<Element, StageView>();
  private readonly observer: IntersectionObserver | null;
  private frameRequest = 0;
  private lost = false;
  /** Number of times the shared context was lost; tests assert it stays 0. */
  contextLosses = 0;
  /** Number of frames rendered so far, for tests and benchmarks. */
  framesRendered = 0;
  /** Milliseconds of main-thread time spent in the stage's frame callbacks so far (animations, drawing, copies), for benchmarks. */
  frameMilliseconds = 0;

  private constructor(private readonly doc: Document) {
    const view = doc.defaultView;
    this.observer =
      view && 'IntersectionObserver' in view
        ? new view.IntersectionObserver((entries) => this.onIntersection(entries), { rootMargin: '64px' })
        : null;
    doc.addEventListener('visibilitychange', () => {
      const shown = doc.visibilityState !== 'hidden';
      for (const view of this.visible) view.visibilityChanged?.(shown);
      if (shown) this.schedule();
    });
    // On paper every figure is a still of its current state, drawn now (print-figures.ts).
    if (view) watchPrinting(view, () => this.views, (v) => this.renderNow(v));
  }

  /** Starts drawing a view; it renders as soon as it is on screen. */
  register(view: StageView): void {
    this.views.add(view);
    this.byElement.set(view.element, view);
    this.dirty.add(view);
    if (this.observer) this.observer.observe(view.element);
    else {
      this.visible.add(view);
      view.visibilityChanged?.(this.doc.visibilityState !== 'hidden');
    }
  }

  /**
   * A renderer that draws straight into `canvas` for `view`, while the page has fewer than
   * {@link contextBudget} of them; null when the budget is spent or WebGL refuses, and the view
   * then draws through the shared renderer (and copies). Call before anything else takes a
   * context of `canvas`.
   */
  acquireContext(view: StageView, canvas: HTMLCanvasElement, { multisample = true }: { multisample?: boolean } = {}): WebGLRenderer | null {
    const existing = this.direct.get(view);
    if (existing) return existing;
    if (this.direct.size >= this.contextBudget) return null;
    let renderer: WebGLRenderer;
    try {
      renderer = new WebGLRenderer({ canvas, antialias: multisample, alpha: true, premultipliedAlpha: true, preserveDrawingBuffer: this.preserveDrawingBuffer });
    } catch {
      return null;
    }
    renderer.setPixelRatio(1);
    renderer.setClearColor(0x000000, 0);
    renderer.autoClear = true;
    canvas.addEventListener('webglcontextlost', (event) => {
      if (this.direct.get(view) !== renderer) return; // given back on purpose
      event.preventDefault();
      this.lostDirect.add(view);
      this.contextLosses++;
    });
    canvas.addEventListener('webglcontextrestored', () => {
      if (this.direct.get(view) !== renderer) return;
      this.lostDirect.delete(view);
      view.contextRestored?.();
      this.invalidate(view);
    });
    this.direct.set(view, renderer);
    return renderer;
  }

  /** Number of figures drawing into a context of their own right now. */
  get directContexts(): number {
    return this.direct.size;
  }

  /** Whether `view` draws into its own context (no copy). */
  isDirect(view: StageView): boolean {
    return this.direct.has(view);
  }

  /** Stops drawing a view and forgets it; its own context, if any, is given back at once. */
  unregister(view: StageView): void {
    const own = this.direct.get(view);
    if (own) {
      this.direct.delete(view);
      this.lostDirect.delete(view);
      own.dispose();
      own.forceContextLoss();
    }
    this.views.delete(view);
    this.visible.delete(view);
    this.dirty.delete(view);
    this.lastFrame.delete(view);
    this.byElement.delete(view.element);
    this.observer?.unobserve(view.element);
    if (this.views.size === this.direct.size) this.releaseRenderer();
  }

  /** Asks for the view to be redrawn on the next frame (if it is visible). */
  invalidate(view: StageView): void {
    this.dirty.add(view);
    if (this.visible.has(view)) this.schedule();
  }

  /** Whether the view is currently on screen (in the viewport, in a tab that is shown). */
  isVisible(view: StageView): boolean {
    return this.visible.has(view) && this.doc.visibilityState !== 'hidden';
  }

  /** Schedules a frame; animating views call this when they start. */
  schedule(): void {
    if (this.frameRequest !== 0) return;
    const win = this.doc.defaultView;
    if (!win) return;
    this.frameRequest = win.requestAnimationFrame((time) => this.frame(time));
  }

  /** Renders every pending visible view now (tests use this instead of waiting a frame). */
  flush(time = performance.now()): void {
    if (this.frameRequest !== 0) {
      this.doc.defaultView?.cancelAnimationFrame(this.frameRequest);
      this.frameRequest = 0;
    }
    this.frame(time);
  }

  /** Renders one view immediately, visible or not (tests, screenshots, exports). */
  renderNow(view: StageView, time = performance.now()): void {
    if (!this.views.has(view)) return;
    const renderer = this.rendererFor(view);
    if (!renderer) return;
    this.dirty.delete(view);
    view.renderFrame(renderer, time, 0);
    this.framesRendered++;
  }

  /** The renderer `view` draws with: its own, or the shared one; null while that context is lost. */
  private rendererFor(view: StageView): WebGLRenderer | null {
    const own = this.direct.get(view);
    if (own) return this.lostDirect.has(view) ? null : own;
    return this.lost ? null : this.getRenderer();
  }

  private frame(time: number): void {
    const started = performance.now();
    try {
      this.drawFrame(time);
    } finally {
      this.frameMilliseconds += performance.now() - started;
    }
  }

  private drawFrame(time: number): void {
    this.frameRequest = 0;
    let again = false;
    for (const view of this.visible) {
      if (!view.animating && !this.dirty.has(view)) {
        this.lastFrame.delete(view);
        continue;
      }
      const renderer = this.rendererFor(view);
      if (!renderer) continue;
      const last = this.lastFrame.get(view);
      const dt = last === undefined ? 0 : Math.min(MAX_DT, Math.max(0, (time - last) / 1000));
      this.dirty.delete(view);
      view.renderFrame(renderer, time, dt);
      this.framesRendered++;
      if (view.animating) {
        this.lastFrame.set(view, time);
        again = true;
      } else {
        this.lastFrame.delete(view);
      }
    }
    if (again && this.doc.visibilityState !== 'hidden') this.schedule();
  }

  private onIntersection(entries: IntersectionObserverEntry[]): void {
    let any = false;
    for (const entry of entries) {
      const view = this.byElement.get(entry.target);
      if (!view) continue;
      const was = this.visible.has(view);
      if (entry.isIntersecting) {
        this.visible.add(view);
        any = true;
      } else {
        this.visible.delete(view);
        this.lastFrame.delete(view);
      }
      if (was !== entry.isIntersecting && this.doc.visibilityState !== 'hidden') view.visibilityChanged?.(entry.isIntersecting);
    }
    if (any) this.schedule();
  }

  private getRenderer(): WebGLRenderer | null {
    if (this.renderer) return this.renderer;
    const canvas = this.doc.createElement('canvas');
    canvas.addEventListener('webglcontextlost', (event) => {
      // A context we released on purpose is not a loss.
      if (this.renderer?.domElement !== canvas) return;
      event.preventDefault();
      this.lost = true;
      this.contextLosses++;
    });
    canvas.addEventListener('webglcontextrestored', () => {
      this.lost = false;
      for (const view of this.views) {
        if (this.direct.has(view)) continue;
        view.contextRestored?.();
        this.dirty.add(view);
      }
      this.schedule();
    });
    try {
      this.renderer = new WebGLRenderer({ canvas, antialias: true, alpha: true, premultipliedAlpha: true });
    } catch (error) {
      console.error('Anima: WebGL is not available, figures cannot be drawn.', error);
      return null;
    }
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(0x000000, 0);
    this.renderer.autoClear = true;
    return this.renderer;
  }

  private releaseRenderer(): void {
    const renderer = this.renderer;
    if (!renderer) return;
    this.renderer = null;
    renderer.dispose();
    // Give the context back now rather than when the canvas is garbage collected.
    renderer.forceContextLoss();
  }

  /** Grows the shared canvas to at least w × h device pixels (it never shrinks while in use). */
  static ensureSize(renderer: WebGLRenderer, width: number, height: number): void {
    const canvas = renderer.domElement;
    if (canvas.width >= width && canvas.height >= height) return;
    renderer.setSize(Math.max(canvas.width, width), Math.max(canvas.height, height), false);
  }
}
