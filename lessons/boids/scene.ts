/**
 * The boids figure: a 2D (Figure2D) or 3D (Figure3D) view of the flock, the whole flock one
 * mesh whose vertices arrive ready-made from the worker that flies the flock (`flock-model.ts`,
 * `boid-shape.ts`) — the page swaps them in and uploads them; obstacles, the goal, and
 * for the selected boid its neighbourhood and urge vectors (Fig 16.28, left: line thickness
 * shows importance, here the urge's rank in the priority order). On the torus, what the
 * selected boid sees through an edge is drawn where the torus puts it (`torus.ts`).
 *
 * @module
 */

import {
  BoxGeometry, BufferAttribute, BufferGeometry, Color, DoubleSide, EdgesGeometry, LineBasicMaterial, LineSegments, Mesh, MeshBasicMaterial, MeshStandardMaterial, Plane, Raycaster,
  SphereGeometry, Vector2, Vector3,
} from 'three';
import { URGES, type BoidInspection, type Urge } from '../../src/math/flocking/boids.ts';
import { circlePoints } from '../../src/math/shared/circle.ts';
import { FigureController, type FigureHost } from '../../src/render/figure-controller.ts';
import { Figure2D } from '../../src/render/figure-2d.ts';
import { Figure3D } from '../../src/render/figure-3d.ts';
import { HandleLayer, type MovePhase } from '../../src/render/handles.ts';
import { PointSet } from '../../src/render/points.ts';
import { PolygonFill } from '../../src/render/polygon.ts';
import { Polyline } from '../../src/render/polyline.ts';
import { ObjectPool } from '../../src/render/pool.ts';
import { VisiblePlay } from '../../src/ui/visible-play.ts';
import { BoidMesh } from './boid-mesh.ts';
import { urgeColors, type BoidColors } from './colors.ts';
import type { FlockView } from './flock-view.ts';
import { parsePriorities } from './scenarios.ts';
import { sectorOutline } from './sector.ts';
import { nearestImage, polygonInWorld, segmentInWorld } from './torus.ts';
import type { View } from './state.ts';

export { urgeColors } from './colors.ts';

/** What the scene reads from the element. */
export interface BoidsView extends FigureHost {
  readonly view: View;
  /** Boids asked for (the flock's size once the worker has it). */
  readonly count: number;
  /** The figure's colours in the page's theme (a new object when the theme changed). */
  readonly colors: BoidColors;
  readonly flock: FlockView | null;
  readonly obstacles: number[][];
  readonly goal: number[][];
  readonly selected: number;
  readonly neighborradius: number;
  readonly fieldofview: number;
  readonly priorities: string;
  readonly inspection: BoidInspection | null;
  /** The box the flock lives in. */
  readonly size: number[];
  /** The reader clicked the figure at a world point (on the plane z = 0 in 3D) and screen point (CSS px). */
  figureClicked(x: number, y: number, z: number, px: number, py: number): void;
  moveHandle(id: string, x: number, y: number, phase: MovePhase): void;
  /** Runs or pauses the simulation (the scene calls it only while the figure is on screen). */
  runSimulation(on: boolean): void;
}

type Parts = ReturnType<BoidsScene['createParts']>;

/**
 * Above this many boids the figure is made without multisampling: on software WebGL it roughly
 * halves a dense flock's frame (10,000 cones in 3D: 280 → 160 ms), and boids that small gain
 * little from smooth edges.
 */
export const DENSE_FLOCK = 2000;

export class BoidsScene extends FigureController<Figure2D | Figure3D> {
  /** The view and box the figure was made for (a new view or box needs a new figure). */
  private view: View | null = null;
  private box = '';
  /** The colours the figure was built with (a new theme builds it anew). */
  private colors: BoidColors | null = null;
  /** Whether the figure was made for a dense flock (no multisampling). */
  private dense = false;
  private handles: HandleLayer | null = null;
  private parts: Parts | null = null;
  private boids: BoidMesh | null = null;
  private readonly scratch = new Vector3();
  /** Runs the flock while the reader wants it and the figure is on screen. */
  private readonly gate = new VisiblePlay((on) => this.host.runSimulation(on));
  /** The selected boid's links as drawn (world coordinates, pairs of points), for tests. */
  links: number[][][] = [];
  /** The selected boid's wedge of vision as drawn, one polygon per piece, for tests. */
  wedge: number[][][] = [];

  constructor(protected override readonly host: BoidsView) {
    super(host);
  }

  override hostUpdated(): void {
    if (this.figure && (this.view !== this.host.view || this.box !== this.host.size.join() || this.colors !== this.host.colors || this.dense !== this.host.count > DENSE_FLOCK)) this.hostDisconnected();
    super.hostUpdated();
  }

  /** Number of boids drawn (tests). */
  get boidCount(): number {
    return this.boids?.count ?? 0;
  }

  /** Screen position (CSS px, figure-relative) of boid i, for tests and picking. */
  boidOnScreen(i: number): [number, number] | null {
    const flock = this.host.flock;
    const figure = this.figure;
    if (!flock || !figure || i < 0 || i >= flock.count) return null;
    const d = flock.dimensions;
    const p = flock.positions;
    if (figure instanceof Figure2D) return figure.worldToScreen(p[i * d]!, p[i * d + 1]!);
    const [x, y] = figure.worldToScreen(p[i * d]!, p[i * d + 1]!, p[i * d + 2]!);
    return [x, y];
  }

  /** The boid drawn nearest to a screen point, within `radius` CSS px, or −1. */
  pick(px: number, py: number, radius = 14): number {
    const flock = this.host.flock;
    if (!flock) return -1;
    let best = -1;
    let bestDistance = radius * radius;
    for (let i = 0; i < flock.count; i++) {
      const s = this.boidOnScreen(i);
      if (!s) continue;
      const q = (s[0] - px) ** 2 + (s[1] - py) ** 2;
      if (q < bestDistance) {
        bestDistance = q;
        best = i;
      }
    }
    return best;
  }

  /** The reader wants the flock playing (or paused). */
  play(on: boolean): void {
    this.gate.play(on);
  }

  /** Draws the flock as the latest snapshot has it. */
  refresh(): void {
    this.drawFlock();
  }

  protected createFigure(): Figure2D | Figure3D {
    const view = this.host.view;
    const size = this.host.size;
    const label = `Flock of boids (${view === '2d' ? 'seen from above' : 'in 3D'}); click to place obstacles or the goal, or to select a boid`;
    const distance = 96 * (size[0]! / 60);
    this.dense = this.host.count > DENSE_FLOCK;
    const multisample = !this.dense;
    return view === '2d'
      ? new Figure2D({
          label,
          bounds: [-size[0]! / 2, -size[1]! / 2, size[0]! / 2, size[1]! / 2],
          // The bottom margin keeps the world's lower-right corner clear of the view buttons (28 px, 6 px from the edge).
          padding: { top: 8, right: 8, left: 8, bottom: 40 },
          multisample,
        })
      : new Figure3D({ label, position: [0, distance / 3, distance], target: [0, 0, 0], multisample });
  }

  protected setUp(figure: Figure2D | Figure3D): void {
    this.view = this.host.view;
    this.box = this.host.size.join();
    this.colors = this.host.colors;
    this.parts = this.createParts(figure);
    this.boids = new BoidMesh(figure.scene, this.colors.flock);
    if (figure instanceof Figure2D) {
      this.handles = new HandleLayer(figure, { groupLabel: 'Goal and obstacles', onMove: (id, x, y, phase) => this.host.moveHandle(id, x, y, phase) });
    }
    this.listenForClicks(figure);
    this.gate.attach(figure);
  }

  protected override tearDown(): void {
    this.gate.attach(null);
    this.handles?.dispose();
    this.handles = null;
    this.parts = null;
    this.boids = null;
    this.view = null;
    this.colors = null;
  }

  private createParts(figure: Figure2D | Figure3D) {
    const scene = figure.scene;
    const three = figure instanceof Figure3D;
    const c = this.host.colors;
    const add = <T extends import('three').Object3D>(o: T): T => {
      scene.add(o);
      return o;
    };
    const size = this.host.size;
    if (three) {
      add(new LineSegments(new EdgesGeometry(new BoxGeometry(size[0], size[1], size[2])), new LineBasicMaterial({ color: new Color(c.world), transparent: true, opacity: 0.5 })));
    } else {
      const [hx, hy] = [size[0]! / 2, size[1]! / 2];
      add(new Polyline({ color: c.world, width: 1, opacity: 0.6, z: -5 })).setPoints([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]], true);
    }
    return {
      obstacles2d: new ObjectPool(scene, () => new PolygonFill({ color: c.obstacle, opacity: 0.25, z: -4 })),
      obstacleRims: new ObjectPool(scene, () => new Polyline({ color: c.obstacle, width: 1.5, z: -3 })),
      obstacles3d: new ObjectPool(scene, () => new Mesh(new SphereGeometry(1, 32, 16), new MeshStandardMaterial({ color: new Color(c.obstacle), transparent: true, opacity: 0.55 }))),
      goal: add(new PointSet({ color: c.goal, size: 16, z: 20 })),
      wedges: new ObjectPool(scene, () => new PolygonFill({ color: c.perception, opacity: 0.12, z: -2 })),
      wedgeRims: new ObjectPool(scene, () => new Polyline({ color: c.perception, width: 1, opacity: 0.8, z: -1 })),
      sphere: add(new Mesh(new SphereGeometry(1, 32, 16), new MeshBasicMaterial({ color: new Color(c.perception), transparent: true, opacity: 0.12, depthWrite: false, side: DoubleSide }))),
      links: add(new LineSegments(new BufferGeometry(), new LineBasicMaterial({ color: new Color(c.perception), transparent: true, opacity: 0.6, depthTest: false }))),
      neighbours: add(new PointSet({ color: c.perception, size: 7, z: 15 })),
      chosen: add(new PointSet({ color: c.selected, size: 12, z: 16 })),
      urges: URGES.map(() => add(new Polyline({ width: 3, z: 18 }))),
      asked: URGES.map(() => add(new Polyline({ width: 1.5, opacity: 0.45, dash: 4, z: 17 }))),
      result: add(new Polyline({ color: c.selected, width: 2, z: 19 })),
    };
  }

  protected draw(figure: Figure2D | Figure3D): void {
    const parts = this.parts;
    if (!parts) return;
    figure.scene.userData.worldPerPixel = figure instanceof Figure2D ? figure.worldPerPixel : 0.05;
    const three = figure instanceof Figure3D;
    parts.obstacles2d.begin();
    parts.obstacleRims.begin();
    parts.obstacles3d.begin();
    for (const [x, y, z, r] of this.host.obstacles) {
      if (three) {
        const m = parts.obstacles3d.next();
        m.position.set(x!, y!, z!);
        m.scale.setScalar(r!);
      } else {
        const ring = circlePoints(x!, y!, r!, 64);
        parts.obstacles2d.next().setOutline(ring);
        parts.obstacleRims.next().setPoints(ring, true);
      }
    }
    parts.obstacles2d.end();
    parts.obstacleRims.end();
    parts.obstacles3d.end();
    const goal = this.host.goal[0];
    parts.goal.setPoints(goal ? [three ? goal : [goal[0]!, goal[1]!]] : []);
    if (this.handles) {
      this.handles.set([
        ...(goal ? [{ id: 'goal', label: 'Goal', x: goal[0]!, y: goal[1]!, color: this.host.colors.goal }] : []),
        ...this.host.obstacles.map(([x, y], k) => ({ id: `o${k}`, label: `Obstacle ${k + 1}`, x: x!, y: y!, color: this.host.colors.obstacle })),
      ]);
    }
    this.drawFlock();
  }

  /** Swaps in the snapshot's boid shapes and redraws the selected boid's perception. */
  private drawFlock(): void {
    const figure = this.figure;
    if (!figure || !this.parts || !this.boids) return;
    const flock = this.host.flock;
    this.boids.show(flock?.vertices ?? null, flock?.count ?? 0, flock?.dimensions ?? 2);
    this.drawSelection();
    figure.invalidate();
  }

  private drawSelection(): void {
    const parts = this.parts!;
    const { flock, inspection, selected } = this.host;
    const three = this.host.view === '3d';
    const show = !!flock && !!inspection && selected >= 0 && selected < flock.count;
    parts.sphere.visible = show && three;
    parts.links.visible = show;
    parts.neighbours.visible = show;
    parts.chosen.visible = show;
    parts.result.visible = show;
    parts.wedges.begin();
    parts.wedgeRims.begin();
    this.links = [];
    this.wedge = [];
    for (const l of [...parts.urges, ...parts.asked]) l.visible = false;
    if (!show || !flock || !inspection) {
      parts.wedges.end();
      parts.wedgeRims.end();
      return;
    }
    const d = flock.dimensions;
    const p = flock.positions;
    const v = flock.velocities;
    const size = flock.size;
    const wrap = flock.wrap;
    const here = [p[selected * d]!, p[selected * d + 1]!, d === 3 ? p[selected * d + 2]! : 0];
    const r = this.host.neighborradius;
    if (three) {
      parts.sphere.position.set(here[0]!, here[1]!, here[2]!);
      parts.sphere.scale.setScalar(r);
    } else {
      const heading = Math.atan2(v[selected * d + 1]!, v[selected * d]!) || 0;
      const outline = sectorOutline(here[0]!, here[1]!, r, heading, (this.host.fieldofview * Math.PI) / 180);
      // Cut at the box; on the torus the overhang comes back in at the opposite edge.
      this.wedge = polygonInWorld(outline, size, wrap);
      for (const piece of this.wedge) {
        parts.wedges.next().setOutline(piece);
        parts.wedgeRims.next().setPoints(piece, true);
      }
    }
    parts.wedges.end();
    parts.wedgeRims.end();
    // Lines to the flockmates it sees, to their nearest image on a torus, cut at the box edges.
    const seen = inspection.neighbours;
    const segments: number[][][] = [];
    const dots: number[][] = [];
    for (const j of seen) {
      const q = [p[j * d]!, p[j * d + 1]!, d === 3 ? p[j * d + 2]! : 0];
      dots.push(q);
      if (three) {
        const image = wrap ? [0, 1, 2].map((c) => here[c]! + (q[c]! - here[c]!) - size[c]! * Math.round((q[c]! - here[c]!) / size[c]!)) : q;
        segments.push([here, image]);
      } else {
        const image = wrap ? nearestImage(here, q, size) : [q[0]!, q[1]!];
        for (const [a, b] of segmentInWorld(here, image, size, wrap)) segments.push([[a[0]!, a[1]!, 0], [b[0]!, b[1]!, 0]]);
      }
    }
    this.links = segments;
    let attribute = parts.links.geometry.getAttribute('position') as BufferAttribute | undefined;
    if (!attribute || attribute.count < segments.length * 2) {
      attribute = new BufferAttribute(new Float32Array(Math.max(64, segments.length * 2) * 6), 3);
      parts.links.geometry.setAttribute('position', attribute);
    }
    const links = attribute.array as Float32Array;
    segments.forEach(([a, b], k) => {
      for (let c = 0; c < 3; c++) {
        links[k * 6 + c] = a![c]!;
        links[k * 6 + 3 + c] = b![c]!;
      }
    });
    attribute.needsUpdate = true;
    parts.links.geometry.setDrawRange(0, segments.length * 2);
    parts.neighbours.setPoints(dots);
    parts.chosen.setPoints([here]);
    // Urge vectors: length ∝ acceleration (a full budget spans 1.6 neighbourhood radii),
    // solid for what was granted, dashed for what was asked; thicker for higher priority.
    const scale = (1.6 * r) / Math.max(1e-9, flock.maxAcceleration);
    const order = parsePriorities(this.host.priorities);
    URGES.forEach((urge: Urge, u) => {
      const asked = inspection.requests[urge];
      const m = Math.hypot(...asked);
      if (m < 1e-9) return;
      const rank = Math.max(0, order.indexOf(urge));
      const tip = (f: number) => [here[0]! + asked[0]! * scale * f, here[1]! + asked[1]! * scale * f, here[2]! + (asked[2] ?? 0) * scale * f];
      const color = urgeColors[urge];
      const solid = parts.urges[u]!;
      solid.widthPx = 7 - rank; // importance as thickness, after Fig 16.28
      solid.setColor(color).setPoints([here, tip(inspection.granted[urge])]);
      solid.visible = inspection.granted[urge] > 0;
      const dashed = parts.asked[u]!;
      dashed.setColor(color).setPoints([here, tip(1)]);
      dashed.visible = inspection.granted[urge] < 1;
    });
    const a = inspection.acceleration;
    parts.result.setPoints([here, [here[0]! + a[0]! * scale, here[1]! + a[1]! * scale, here[2]! + (a[2] ?? 0) * scale]]);
  }

  private listenForClicks(figure: Figure2D | Figure3D): void {
    let down: { x: number; y: number } | null = null;
    figure.canvas.addEventListener('pointerdown', (e) => (down = { x: e.clientX, y: e.clientY }));
    figure.canvas.addEventListener('click', (e) => {
      // A drag pans or orbits the view; only a click without movement places or selects.
      if (down && Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      const rect = figure.element.getBoundingClientRect();
      const px = e.clientX - rect.left;
      const py = e.clientY - rect.top;
      if (figure instanceof Figure2D) {
        const [x, y] = figure.screenToWorld(px, py);
        this.host.figureClicked(x, y, 0, px, py);
        return;
      }
      const ray = new Raycaster();
      ray.setFromCamera(new Vector2((px / figure.width) * 2 - 1, 1 - (py / figure.height) * 2), figure.camera);
      const hit = ray.ray.intersectPlane(new Plane(new Vector3(0, 0, 1), 0), this.scratch);
      if (hit) this.host.figureClicked(hit.x, hit.y, 0, px, py);
    });
  }
}
