/**
 * The L-system figure: the turtle's segments in chunks as the worker sends them
 * (`lsystem-job.ts`) — each chunk one line-segments object over the chunk's own transferred
 * arrays, fat `LineSegments2` for drawings a reader can follow segment by segment, native
 * `LineSegments` hairlines for big ones — leaves as one `InstancedMesh` whose matrices also come
 * from the worker, and labels at the nonterminals (Fig 16.27), in a `Figure2D` or a `Figure3D`.
 * Chunks are added a few per frame, so a drawing of a million segments grows on screen instead
 * of freezing the page while it uploads.
 *
 * @module
 */

import {
  BufferAttribute, BufferGeometry, CircleGeometry, InstancedInterleavedBuffer, LineBasicMaterial, LineSegments, InstancedMesh, InterleavedBufferAttribute, MeshBasicMaterial, MeshStandardMaterial,
  IcosahedronGeometry, Vector4, type Scene, type WebGLRenderer,
} from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';
import { FigureController, type FigureHost } from '../../src/render/figure-controller.ts';
import { Figure2D } from '../../src/render/figure-2d.ts';
import { Figure3D } from '../../src/render/figure-3d.ts';
import { LabelPool } from '../../src/render/pool.ts';
import { MAX_LABELS, type DrawingSummary } from './lsystem-job.ts';
import type { View } from './state.ts';


const LEAF = '#5fa83a';
/** Chunks turned into drawing objects per frame (each about 3 MB to upload: a million segments in eight frames; 12 MB in one frame made the page wait 0.1 s for software WebGL to take it). */
const CHUNKS_PER_FRAME = 2;

/** What the scene reads from the lesson element. */
export interface LsystemView extends FigureHost {
  readonly view: View;
  readonly labels: boolean;
  /** Called when every chunk of the drawing is on screen. */
  drawingShown(): void;
}

/** One chunk of a drawing as it arrived: segments [offset, offset + count). */
export interface Chunk {
  offset: number;
  count: number;
  positions: Float32Array;
  colours: Float32Array;
}

const viewport = new Vector4();

/** A chunk of segments as instanced fat lines, over the chunk's own arrays. */
class ChunkLines extends LineSegments2 {
  declare material: LineMaterial;
  widthPx = 2;

  constructor(chunk: Chunk, material: LineMaterial) {
    const geometry = new LineSegmentsGeometry();
    const positions = new InstancedInterleavedBuffer(chunk.positions, 6, 1);
    const colours = new InstancedInterleavedBuffer(chunk.colours, 6, 1);
    geometry.setAttribute('instanceStart', new InterleavedBufferAttribute(positions, 3, 0));
    geometry.setAttribute('instanceEnd', new InterleavedBufferAttribute(positions, 3, 3));
    geometry.setAttribute('instanceColorStart', new InterleavedBufferAttribute(colours, 3, 0));
    geometry.setAttribute('instanceColorEnd', new InterleavedBufferAttribute(colours, 3, 3));
    geometry.instanceCount = chunk.count;
    super(geometry, material);
    this.frustumCulled = false;
  }

  show(segments: number): void {
    this.geometry.instanceCount = segments;
  }

  override onBeforeRender(renderer: WebGLRenderer, ...rest: unknown[]): void {
    const scene = rest[0] as Scene;
    renderer.getViewport(viewport);
    this.material.resolution.set(viewport.z, viewport.w);
    this.material.linewidth = this.widthPx * ((scene.userData.pixelRatio as number | undefined) ?? 1);
  }
}

/**
 * Above this many segments the drawing uses hairlines: native `LineSegments`, without
 * multisampling. They cost two vertices a segment instead of an instanced quad: on software
 * WebGL (SwiftShader) an instanced fat line costs about 15 µs a segment (10,000: 150 ms a
 * frame; 40,000: 0.65 s — measured side by side, issue 21), so past a few thousand segments,
 * where one segment is no longer followed by eye, the fat lines would stall the page.
 */
export const HAIRLINE_SEGMENTS = 4_000;

/** A chunk of segments as hairlines, over the chunk's own arrays. */
class ChunkHairlines extends LineSegments {
  declare geometry: BufferGeometry;

  constructor(chunk: Chunk, material: LineBasicMaterial) {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(chunk.positions, 3));
    geometry.setAttribute('color', new BufferAttribute(chunk.colours, 3));
    super(geometry, material);
    this.frustumCulled = false;
  }

  show(segments: number): void {
    this.geometry.setDrawRange(0, 2 * segments);
  }
}

type ChunkObject = ChunkLines | ChunkHairlines;

/** Whether a drawing is drawn in hairlines. */
function isHairline(summary: DrawingSummary): boolean {
  return summary.segmentCount > HAIRLINE_SEGMENTS;
}

export class LsystemScene extends FigureController<Figure2D | Figure3D> {
  /** The view the figure was made for (a new view needs a new figure). */
  private kind: View | null = null;
  /** The drawing: what it is, its leaves, and the chunks received so far (kept across a new figure). */
  private summary: DrawingSummary | null = null;
  private leafMatrices: Float32Array | null = null;
  private chunks: Chunk[] = [];
  private expected = 0;
  /** Chunks waiting to become drawing objects, and those made. */
  private queue: Chunk[] = [];
  private objects: ChunkObject[] = [];
  private fatMaterial: LineMaterial | null = null;
  private thinMaterial: LineBasicMaterial | null = null;
  private leaves: InstancedMesh | null = null;
  private labelPool: LabelPool | null = null;
  private stopFeeding: (() => void) | null = null;
  private revealed = 1;
  private fitDone = false;
  /** Whether the figure was made for hairlines (no multisampling), or for fat lines (multisampled edges). */
  private hairlineFigure = false;

  constructor(protected override readonly host: LsystemView) {
    super(host);
  }

  /**
   * Chunks still to be put on screen: those of the drawing begun last that have not arrived, and
   * those that arrived and wait for a frame. (Not counted from the objects on screen: until the new
   * drawing's first chunk takes their place, those are the old drawing's.)
   */
  get pending(): number {
    return this.summary ? Math.max(0, this.expected - this.chunks.length) + this.queue.length : 0;
  }

  /** How much of the drawing the growth animation shows (1 = all of it). */
  get revealedFraction(): number {
    return this.revealed;
  }

  /** Shows the first `fraction` of the segments and leaves, in the order the turtle drew them (growth animation). */
  reveal(fraction: number): void {
    this.revealed = Math.min(1, Math.max(0, fraction));
    this.applyReveal();
    this.figure?.invalidate();
  }

  /** A new drawing begins: what it is and its leaves; its `chunks` chunks follow with {@link addChunk}. */
  beginDrawing(summary: DrawingSummary, leafMatrices: Float32Array, chunks: number): void {
    this.summary = summary;
    this.leafMatrices = leafMatrices;
    this.chunks = [];
    this.queue = [];
    this.expected = chunks;
    this.revealed = 1;
    this.fitDone = false;
    // Hairlines are drawn without multisampling (see createFigure): crossing the threshold makes the figure anew.
    if (this.figure && this.hairlineFigure !== isHairline(summary)) {
      this.hostDisconnected();
      this.hostUpdated();
    }
    // The old drawing stays until the first chunk of the new one is ready to take its place.
    if (chunks === 0) this.clearObjects();
    this.setLeaves();
    this.placeLabels();
    this.frame();
    this.feed();
  }

  /**
   * The drawing begun last stops where it is (a cancel, a job replaced or ended before all its
   * chunks came): the chunks received are all there will be. With none received the old drawing
   * goes too, since the summary already describes the new one.
   */
  endDrawing(): void {
    this.expected = this.chunks.length;
    if (this.chunks.length === 0) {
      this.clearObjects();
      this.figure?.invalidate();
    }
    this.feed();
  }

  /** One chunk of the drawing begun last. */
  addChunk(chunk: Chunk): void {
    this.chunks.push(chunk);
    this.queue.push(chunk);
    this.feed();
  }

  override hostUpdated(): void {
    if (this.figure && this.kind !== this.host.view) this.hostDisconnected();
    super.hostUpdated();
  }

  protected createFigure(): Figure2D | Figure3D {
    const label = 'The turtle’s drawing of the derived word';
    // A big drawing's hairlines cost four times as much a frame multisampled on software WebGL (a
    // million: 1.5 s against 0.4 s), and fat lines need the multisampling for smooth edges.
    this.hairlineFigure = !!this.summary && isHairline(this.summary);
    const multisample = !this.hairlineFigure;
    return this.host.view === '3d'
      ? new Figure3D({ label: `${label}, in 3D: drag or use the arrow keys to turn it`, position: [6, 4, 8], fov: 38, multisample })
      : new Figure2D({ label, bounds: [-2, -1, 2, 4], multisample });
  }

  protected setUp(figure: Figure2D | Figure3D): void {
    this.kind = this.host.view;
    this.fatMaterial = new LineMaterial({ vertexColors: true, linewidth: 2, transparent: false });
    this.fatMaterial.depthTest = this.kind === '3d';
    this.thinMaterial = new LineBasicMaterial({ vertexColors: true });
    this.labelPool = new LabelPool(figure.scene, () => figure.addLabel(''));
    this.objects = [];
    this.leaves = null;
    // A new figure (another view, the element back on the page): draw what was received again.
    this.queue = this.chunks.slice();
    this.fitDone = false;
    this.setLeaves();
    this.placeLabels();
    this.feed();
  }

  protected override tearDown(): void {
    this.stopFeeding?.();
    this.stopFeeding = null;
    this.kind = null;
    this.objects = [];
    this.leaves = null;
    this.labelPool = null;
    this.fatMaterial = null;
    this.thinMaterial = null;
  }

  protected draw(figure: Figure2D | Figure3D): void {
    if (this.takeFit()) this.fitDone = false;
    this.frame();
    this.placeLabels();
    void figure;
  }

  /** Turns queued chunks into drawing objects, a few per frame, until none is left. */
  private feed(): void {
    const figure = this.figure;
    if (!figure || this.stopFeeding || this.queue.length === 0) {
      if (this.queue.length === 0 && this.summary && this.objects.length >= this.expected) this.host.drawingShown();
      return;
    }
    this.stopFeeding = figure.animate(() => {
      for (let k = 0; k < CHUNKS_PER_FRAME && this.queue.length > 0; k++) this.addObject(this.queue.shift()!);
      this.applyReveal();
      if (this.queue.length > 0) return true;
      this.stopFeeding = null;
      if (this.objects.length >= this.expected) this.host.drawingShown();
      return false;
    });
  }

  private addObject(chunk: Chunk): void {
    const figure = this.figure;
    const summary = this.summary;
    if (!figure || !summary) return;
    if (chunk.offset === 0) this.clearObjects(); // the new drawing takes the old one's place
    const n = summary.segmentCount;
    const thin = isHairline(summary);
    const object: ChunkObject = thin ? new ChunkHairlines(chunk, this.thinMaterial!) : new ChunkLines(chunk, this.fatMaterial!);
    if (object instanceof ChunkLines) {
      // Thick lines while a drawing is small enough to read symbol by symbol.
      object.widthPx = n <= 300 ? 3 : 2;
    }
    object.userData.offset = chunk.offset;
    object.userData.count = chunk.count;
    figure.scene.add(object);
    this.objects.push(object);
  }

  private clearObjects(): void {
    for (const o of this.objects) {
      o.removeFromParent();
      o.geometry.dispose();
    }
    this.objects = [];
  }

  /** Fits the view to the drawing once it is known (and after a preset or reset asked for it). */
  private frame(): void {
    const figure = this.figure;
    const summary = this.summary;
    if (!figure || !summary || figure.width === 0) return;
    if (!this.fitDone) {
      this.fitDone = true;
      this.fit(summary);
    } else if (figure instanceof Figure2D) {
      // The home view follows the drawing, so "fit" always shows all of it; the reader's pan and zoom stay.
      figure.setBounds(drawingBounds(summary), { keepUserView: true });
    }
  }

  private setLeaves(): void {
    const figure = this.figure;
    const summary = this.summary;
    const matrices = this.leafMatrices;
    if (!figure) return;
    const n = summary?.leafCount ?? 0;
    if (this.leaves && this.leaves.instanceMatrix.count !== Math.max(1, n)) {
      this.leaves.removeFromParent();
      this.leaves.geometry.dispose();
      (this.leaves.material as MeshBasicMaterial).dispose();
      this.leaves.dispose();
      this.leaves = null;
    }
    if (!this.leaves) {
      // Twenty faces a leaf, not a fine sphere: software WebGL pays per vertex of every instance,
      // and the 3D bush's 1,284 leaves as 14 × 10 spheres made a frame take half a second (the
      // leaves are a few pixels across: the finer sphere showed nothing more).
      const geometry = this.kind === '3d' ? new IcosahedronGeometry(1, 0) : new CircleGeometry(1, 24);
      const material = this.kind === '3d' ? new MeshStandardMaterial({ color: LEAF, roughness: 0.7 }) : new MeshBasicMaterial({ color: LEAF });
      this.leaves = new InstancedMesh(geometry, material, Math.max(1, n));
      this.leaves.frustumCulled = false;
      this.leaves.renderOrder = 2;
      figure.scene.add(this.leaves);
    }
    if (matrices && n > 0) {
      this.leaves.instanceMatrix.array = matrices;
      this.leaves.instanceMatrix.needsUpdate = true;
    }
    this.leaves.count = n;
    this.applyReveal();
  }

  private applyReveal(): void {
    const summary = this.summary;
    if (!summary) return;
    const segments = Math.round(summary.segmentCount * this.revealed);
    for (const o of this.objects) o.show(Math.max(0, Math.min(o.userData.count as number, segments - (o.userData.offset as number))));
    if (this.leaves) this.leaves.count = Math.round(summary.leafCount * this.revealed);
    this.placeLabels();
  }

  private placeLabels(): void {
    const pool = this.labelPool;
    if (!pool) return;
    const summary = this.summary;
    pool.begin();
    if (summary && this.host.labels && this.revealed >= 1 && summary.markCount <= MAX_LABELS) {
      for (let k = 0; k < summary.markCount; k++) {
        pool.place(summary.markText[k] ?? '', summary.marks[3 * k]!, summary.marks[3 * k + 1]!, 'anima-label nonterminal', summary.marks[3 * k + 2]!);
      }
    }
    pool.end();
  }

  private fit(summary: DrawingSummary): void {
    const figure = this.figure!;
    if (figure instanceof Figure2D) {
      figure.setBounds(drawingBounds(summary));
      return;
    }
    const b = summary.bounds;
    const centre: [number, number, number] = [(b[0]! + b[3]!) / 2, (b[1]! + b[4]!) / 2, (b[2]! + b[5]!) / 2];
    const radius = Math.max(1, Math.hypot(b[3]! - b[0]!, b[4]! - b[1]!, b[5]! - b[2]!) / 2);
    figure.frameSphere(centre, radius, { direction: [0.55, 0.35, 0.76], margin: 1.08 });
  }
}

/** The 2D bounds of a drawing with a fixed 0.6 units of room around it (turtle steps are one unit long). */
export function drawingBounds(geometry: { bounds: ArrayLike<number> }): [number, number, number, number] {
  const b = geometry.bounds;
  const pad = 0.6;
  return [b[0]! - pad, b[1]! - pad, b[3]! + pad, b[4]! + pad];
}
