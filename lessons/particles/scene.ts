/**
 * The particles figure: the particles (a `ParticleCloud`, particle-cloud.ts), the emitter with
 * its cone, the obstacle, the floor and the wind region, with handles for the emitter, its aim,
 * the obstacle and the attractor.
 *
 * @module
 */

import { circlePoints } from '../../src/math/shared/circle.ts';
import { themeColors } from '../../src/render/colors.ts';
import { FigureController, type FigureHost } from '../../src/render/figure-controller.ts';
import { Figure2D } from '../../src/render/figure-2d.ts';
import { HandleLayer, type MovePhase } from '../../src/render/handles.ts';
import { PointSet } from '../../src/render/points.ts';
import { PolygonFill } from '../../src/render/polygon.ts';
import { Polyline } from '../../src/render/polyline.ts';
import { ObjectPool } from '../../src/render/pool.ts';
import { VisiblePlay } from '../../src/ui/visible-play.ts';
import { ParticleCloud } from './particle-cloud.ts';
import { WORLD, frameOf, type ParticleState } from './setup.ts';

/** What the scene reads from the element. */
export interface ParticlesView
  extends FigureHost,
    Pick<ParticleState, 'preset' | 'emitter' | 'direction' | 'spread' | 'obstacle' | 'windregion' | 'wind' | 'winddirection' | 'floor' | 'attractor' | 'pull'> {
  /** The latest snapshot of the pool (see particle-model.ts), or null. */
  readonly particles: { data: Float32Array; count: number; capacity: number } | null;
  moveHandle(id: string, x: number, y: number, phase: MovePhase): void;
  /** Runs or pauses the simulation (the scene calls it only while the figure is on screen). */
  runSimulation(on: boolean): void;
}

const COLOR_NAMES = ['ink', 'curve', 'accent', 'hull', 'polygon', 'left'] as const;

export class ParticlesScene extends FigureController<Figure2D> {
  private handles: HandleLayer | null = null;
  private parts: ReturnType<ParticlesScene['createParts']> | null = null;
  private colors = themeColors(null, COLOR_NAMES);
  /** The scene whose frame the view was last fitted to (a new scene opens on its own frame). */
  private framed: ParticleState['preset'] | null = null;
  /** Runs the system while the reader wants it and the figure is on screen. */
  private readonly gate = new VisiblePlay((on) => this.host.runSimulation(on));

  constructor(protected override readonly host: ParticlesView) {
    super(host);
  }

  /** The reader wants the system playing (or paused). */
  play(on: boolean): void {
    this.gate.play(on);
  }

  /** Takes the latest snapshot's buffers and asks for a frame. */
  refresh(): void {
    const p = this.host.particles;
    if (!this.parts || !this.figure) return;
    this.parts.cloud.show(p?.data ?? null, p?.count ?? 0, p?.capacity ?? 0);
    this.parts.cloud.visible = !!p && p.count > 0;
    this.figure.invalidate();
  }

  protected createFigure(): Figure2D {
    return new Figure2D({
      label: 'Particle system: an emitter, colliders and a wind field',
      bounds: frameOf(this.host.preset),
      // The bottom margin is ground under the view buttons (28 px, 6 px from the edge): they never cover a particle's flight.
      padding: { top: 8, right: 8, left: 8, bottom: 36 },
      // Up to 100,000 soft dots: multisampling would cost four times as much a frame on software WebGL and smooth nothing one can see.
      multisample: false,
    });
  }

  protected setUp(figure: Figure2D, container: Element): void {
    this.colors = themeColors(container, COLOR_NAMES);
    this.parts = this.createParts(figure);
    this.handles = new HandleLayer(figure, { groupLabel: 'Emitter, aim, obstacle and attractor', onMove: (id, x, y, phase) => this.host.moveHandle(id, x, y, phase) });
    this.gate.attach(figure);
  }

  protected override tearDown(): void {
    this.gate.attach(null);
    this.handles?.dispose();
    this.handles = null;
    this.parts = null;
    this.framed = null;
  }

  private createParts(figure: Figure2D) {
    const scene = figure.scene;
    const c = this.colors;
    const add = <T extends import('three').Object3D>(o: T): T => {
      scene.add(o);
      return o;
    };
    return {
      wind: add(new PolygonFill({ color: c.left, opacity: 0.08, z: -10 })),
      windRim: add(new Polyline({ color: c.left, width: 1, dash: 5, opacity: 0.8, z: -9 })),
      windArrows: new ObjectPool(scene, () => new Polyline({ color: c.left, width: 1.5, opacity: 0.7, z: -8 })),
      ground: add(new PolygonFill({ color: c.polygon, opacity: 0.18, z: -7 })),
      floor: add(new Polyline({ color: c.polygon, width: 2, z: -6 })),
      obstacle: add(new PolygonFill({ color: c.hull, opacity: 0.35, z: -5 })),
      obstacleRim: add(new Polyline({ color: c.hull, width: 1.5, z: -4 })),
      cone: add(new Polyline({ color: c.accent, width: 1.25, dash: 4, opacity: 0.8, z: 8 })),
      emitter: add(new PointSet({ color: c.accent, size: 12, z: 9 })),
      cloud: add(new ParticleCloud()),
    };
  }

  protected draw(figure: Figure2D): void {
    const parts = this.parts;
    if (!parts) return;
    figure.scene.userData.worldPerPixel = figure.worldPerPixel;
    const h = this.host;
    const c = this.colors;
    // Each scene opens on the region its particles fill, so none of the figure is empty ground.
    if (h.preset !== this.framed) {
      this.framed = h.preset;
      this.requestFit();
    }
    if (this.takeFit()) figure.setBounds(frameOf(h.preset));
    parts.cloud.setLook(h.preset, c.curve, c.polygon);
    const [x0, , x1] = WORLD;
    parts.floor.setPoints([[x0 - 20, h.floor], [x1 + 20, h.floor]]);
    parts.ground.setOutline([[x0 - 20, h.floor], [x1 + 20, h.floor], [x1 + 20, h.floor - 30], [x0 - 20, h.floor - 30]]);
    const o = h.obstacle[0];
    parts.obstacle.visible = parts.obstacleRim.visible = !!o;
    if (o) {
      const ring = circlePoints(o[0]!, o[1]!, o[2]!, 72);
      parts.obstacle.setOutline(ring);
      parts.obstacleRim.setPoints(ring, true);
    }
    this.drawWind();
    const e = h.emitter[0]!;
    const toward = (angle: number, length: number) => [e[0]! + length * Math.cos((angle * Math.PI) / 180), e[1]! + length * Math.sin((angle * Math.PI) / 180)];
    // Fireworks burst in every direction around random points near the emitter: no cone, no aim.
    const bursts = h.preset === 'fireworks';
    parts.emitter.setPoints([e]);
    parts.cone.setPoints(bursts || h.spread >= 179 ? [] : [toward(h.direction + h.spread, 1.6), e, toward(h.direction - h.spread, 1.6)]);
    const aim = toward(h.direction, 2);
    const pulls = h.pull !== 0;
    this.handles?.set([
      { id: 'emitter', label: bursts ? 'Burst centre' : 'Emitter', x: e[0]!, y: e[1]!, color: c.accent },
      ...(bursts ? [] : [{ id: 'aim', label: 'Aim', x: aim[0]!, y: aim[1]!, color: c.accent, showLabel: true }]),
      ...(o ? [{ id: 'obstacle', label: 'Obstacle', x: o[0]!, y: o[1]!, color: c.hull }] : []),
      ...(pulls ? h.attractor.map((p, k) => ({ id: `attractor${k}`, label: `${h.pull > 0 ? 'Attractor' : 'Repeller'}${h.attractor.length > 1 ? ` ${k + 1}` : ''}`, x: p[0]!, y: p[1]!, color: c.ink })) : []),
    ]);
    this.refresh();
  }

  private drawWind(): void {
    const parts = this.parts!;
    const [a, b] = this.host.windregion;
    const on = !!a && !!b && this.host.wind > 0;
    parts.wind.visible = parts.windRim.visible = on;
    parts.windArrows.begin();
    if (on) {
      const [x0, y0, x1, y1] = [Math.min(a[0]!, b[0]!), Math.min(a[1]!, b[1]!), Math.max(a[0]!, b[0]!), Math.max(a[1]!, b[1]!)];
      const box = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
      parts.wind.setOutline(box);
      parts.windRim.setPoints(box, true);
      // A few arrows show the wind's direction, their length growing with its strength.
      const angle = (this.host.winddirection * Math.PI) / 180;
      const length = Math.min(Math.min(x1 - x0, y1 - y0) * 0.35, 0.4 + this.host.wind / 25);
      const [dx, dy] = [Math.cos(angle) * length, Math.sin(angle) * length];
      for (let i = 1; i <= 3; i++) {
        for (let j = 1; j <= 2; j++) {
          const [cx, cy] = [x0 + ((x1 - x0) * i) / 4, y0 + ((y1 - y0) * j) / 3];
          const [tx, ty] = [cx + dx / 2, cy + dy / 2];
          const back = Math.atan2(dy, dx) + Math.PI;
          parts.windArrows
            .next()
            .setPoints([[cx - dx / 2, cy - dy / 2], [tx, ty], [tx + 0.25 * Math.cos(back + 0.5), ty + 0.25 * Math.sin(back + 0.5)], [tx, ty], [tx + 0.25 * Math.cos(back - 0.5), ty + 0.25 * Math.sin(back - 0.5)]]);
        }
      }
    }
    parts.windArrows.end();
  }
}
