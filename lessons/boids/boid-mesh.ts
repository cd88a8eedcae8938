/**
 * The flock as one mesh: a slim triangle (2D) or a cone (3D) per boid, all in one ordinary draw
 * (`boid-shape.ts` says why not an instanced one). Its vertices are not computed here: the worker
 * writes them into a buffer it transfers, and the mesh takes that array as its own — the page
 * only uploads it. The triangle index is the shape's, repeated once a boid, and built only when
 * the count or the dimension changes.
 *
 * @module
 */

import { BufferAttribute, BufferGeometry, Color, DynamicDrawUsage, Mesh, MeshBasicMaterial, MeshStandardMaterial, type Scene } from 'three';
import { boidShape } from './boid-shape.ts';

export class BoidMesh {
  private mesh: Mesh<BufferGeometry, MeshBasicMaterial | MeshStandardMaterial> | null = null;
  private boids = 0;
  private dimensions = 0;
  private drawn = 0;

  constructor(
    private readonly scene: Scene,
    private readonly color: string,
  ) {}

  /** Number of boids drawn. */
  get count(): number {
    return this.drawn;
  }

  /** Draws `count` boids whose world-space vertices are `vertices` (`boid-shape.ts`; none without them). */
  show(vertices: Float32Array | null, count: number, dimensions: 2 | 3): void {
    if (!vertices || count === 0) {
      this.drawn = 0;
      if (this.mesh) this.mesh.visible = false;
      return;
    }
    const mesh = this.ensure(count, dimensions);
    // Take the snapshot's array as the attribute's own: same length, so the GPU buffer stays and only its contents upload.
    const position = mesh.geometry.getAttribute('position') as BufferAttribute;
    position.array = vertices;
    position.clearUpdateRanges();
    position.needsUpdate = true;
    mesh.visible = true;
    this.drawn = count;
  }

  private ensure(n: number, dimensions: 2 | 3): Mesh<BufferGeometry, MeshBasicMaterial | MeshStandardMaterial> {
    if (this.mesh && this.boids === n && this.dimensions === dimensions) return this.mesh;
    if (this.mesh) {
      this.scene.remove(this.mesh);
      this.mesh.geometry.dispose();
      this.mesh.material.dispose();
    }
    const shape = boidShape(dimensions);
    const perBoid = shape.vertices.length / 3;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(new Float32Array(shape.vertices.length * n), 3).setUsage(DynamicDrawUsage));
    const tris = shape.triangles;
    const index = perBoid * n > 65535 ? new Uint32Array(tris.length * n) : new Uint16Array(tris.length * n);
    for (let i = 0; i < n; i++) for (let k = 0; k < tris.length; k++) index[i * tris.length + k] = i * perBoid + tris[k]!;
    geometry.setIndex(new BufferAttribute(index, 1));
    const color = new Color(this.color);
    // Flat shading takes each face's normal from screen-space derivatives, so the cone needs no normals.
    const material = dimensions === 3 ? new MeshStandardMaterial({ color, flatShading: true }) : new MeshBasicMaterial({ color, depthTest: false, transparent: true, opacity: 0.9 });
    const mesh = new Mesh(geometry, material);
    mesh.name = 'flock';
    mesh.frustumCulled = false;
    mesh.renderOrder = 5;
    this.scene.add(mesh);
    this.mesh = mesh;
    this.boids = n;
    this.dimensions = dimensions;
    return mesh;
  }
}
