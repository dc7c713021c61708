// The scene in the preview's place: the ground, every body drawn instanced (one InstancedMesh
// and one draw call per design, its instances' matrices written per frame from the objects'
// falls, scale 0 before an object's release), the emitter gizmo (a wireframe box, disk or
// point with a centre handle dragged over the ground plane and a corner or rim handle that
// sets its size), and streaks carried by the scene's wind and gusts.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { TriangleMesh } from '../core/core.js';
import type { SceneRun } from '../scene/run.js';
import { diskNormal } from '../scene/emitter.js';
import type { Emitter } from '../scene/scene.js';
import type { SceneFile } from '../scene/scene-document.js';
import type { Stage } from '../render/stage.js';
import type { View } from '../render/view.js';
import { withinTriangles } from './decimate.js';
import { GustDisplay } from './gust-display.js';

/**
 * Triangles of all the bodies together that software rendering draws at playback speed
 * (SwiftShader's cost grows with the triangle count, not the shading: 200 leaves of 720
 * triangles each draw at ~4 frames/s, of 30 at ~30); a GPU draws the full meshes.
 */
const SOFTWARE_TRIANGLE_BUDGET = 6_000;

export const DESIGN_COLOURS = [0xc8731f, 0x3f7fbf, 0x5a9e3a, 0xb0413e, 0x7d5ba6, 0xc9a227];
/** A handle is under the pointer within this many CSS pixels of its centre. */
const HANDLE_PICK_PX = 14;
const STREAKS = 240;
/** Seconds of motion each streak shows. */
const STREAK_SECONDS = 0.25;

type Handle = 'centre' | 'size';

export interface EmitterDrag {
  /** The emitter as the drag so far makes it; `done` at the pointer's release. */
  (emitter: Emitter, done: boolean): void;
}

/** Per object: its poses (x y z qx qy qz qw per frame), release, scale. */
interface Poses {
  design: number;
  slot: number;
  release: number;
  scale: number;
  frames: number;
  pose: Float32Array;
}

export class SceneView {
  readonly view: View;
  readonly controls: OrbitControls;
  private readonly bodies = new THREE.Group();
  private meshes: THREE.InstancedMesh[] = [];
  private poses: Poses[] = [];
  private fps = 30;
  private readonly gizmo = new THREE.Group();
  private readonly handles: Record<Handle, THREE.Mesh>;
  private emitter: Emitter | null = null;
  /** The emitter's wireframe (its extent is framed by frameAll). */
  private emitterFrame: THREE.Object3D | null = null;
  private dragging: Handle | null = null;
  private readonly streakGeometry = new THREE.BufferGeometry();
  private readonly streaks: THREE.LineSegments;
  private readonly particles = new Float32Array(STREAKS * 3);
  private gusts: GustDisplay | null = null;
  private region = { centre: new THREE.Vector3(0, 2, 0), half: new THREE.Vector3(6, 2.5, 6) };
  private streakTime = 0;
  private readonly matrix = new THREE.Matrix4();
  private readonly position = new THREE.Vector3();
  private readonly quaternion = new THREE.Quaternion();
  private readonly scale = new THREE.Vector3();
  /** Called while and when the emitter is dragged by a handle. */
  onEmitterDrag: EmitterDrag | null = null;
  /** Called with the object clicked (null: empty space). */
  onPick: ((object: number | null) => void) | null = null;

  private readonly software: boolean;

  constructor(
    readonly container: HTMLElement,
    stage: Stage,
  ) {
    this.software = stage.software;
    this.view = stage.createView(container, { background: '#c9d5e2', fov: 45 });
    const scene = this.view.scene;
    scene.fog = new THREE.Fog('#c9d5e2', 20, 60);
    scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x8a7f6a, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2);
    sun.position.set(3, 8, 4);
    scene.add(sun);
    const ground = new THREE.Mesh(
      new THREE.PlaneGeometry(120, 120),
      // Unlit (no shadows here, so a lit plane would be one colour anyway): the cheapest fill.
      new THREE.MeshBasicMaterial({ color: 0xd9d2c4 }),
    );
    ground.rotation.x = -Math.PI / 2;
    scene.add(ground);
    const grid = new THREE.GridHelper(20, 20, 0x9c9384, 0xbdb5a6);
    grid.position.y = 0.002;
    scene.add(grid);
    scene.add(this.bodies, this.gizmo);

    const handle = (colour: number) =>
      new THREE.Mesh(
        new THREE.SphereGeometry(0.07, 16, 8),
        new THREE.MeshBasicMaterial({ color: colour, depthTest: false }),
      );
    this.handles = { centre: handle(0x1f6fd1), size: handle(0xd1401f) };
    for (const h of Object.values(this.handles)) h.renderOrder = 2;

    this.streakGeometry.setAttribute(
      'position',
      new THREE.BufferAttribute(new Float32Array(STREAKS * 6), 3),
    );
    this.streaks = new THREE.LineSegments(
      this.streakGeometry,
      new THREE.LineBasicMaterial({ color: 0x4d6f99, transparent: true, opacity: 0.55 }),
    );
    this.streaks.frustumCulled = false;
    scene.add(this.streaks);

    this.view.camera.position.set(7, 5, 9);
    this.controls = new OrbitControls(this.view.camera, this.view.surface);
    this.controls.target.set(0, 1.5, 0);
    this.controls.maxPolarAngle = Math.PI / 2 - 0.02;
    this.controls.addEventListener('change', () => {
      this.sizeHandles();
      this.view.markDirty();
    });
    this.controls.update();
    this.installPointer();
  }

  /** The emitter drawn as a wireframe with its handles. */
  setEmitter(emitter: Emitter, wind: readonly number[]): void {
    this.emitter = emitter;
    this.gizmo.clear();
    const material = new THREE.LineBasicMaterial({ color: 0x1f3f73 });
    const [cx, cy, cz] = emitter.center;
    let frame: THREE.Object3D;
    let size: THREE.Vector3;
    if (emitter.shape === 'box') {
      const box = new THREE.LineSegments(
        new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)),
        material,
      );
      box.scale.set(...(emitter.size.map((s) => Math.max(s, 1e-3)) as [number, number, number]));
      frame = box;
      // A top corner: apart from the centre handle on screen from any side.
      size = new THREE.Vector3(emitter.size[0] / 2, emitter.size[1] / 2, emitter.size[2] / 2);
    } else if (emitter.shape === 'disk') {
      const points = Array.from({ length: 65 }, (_, i) => {
        const a = (i / 64) * 2 * Math.PI;
        return new THREE.Vector3(Math.cos(a) * emitter.radius, 0, Math.sin(a) * emitter.radius);
      });
      const ring = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), material);
      const across = horizontalAcross(wind);
      if (!emitter.horizontal) {
        // Stood up facing the mean wind: its normal the wind's horizontal direction.
        ring.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), across.normal);
      }
      frame = ring;
      size = across.side.clone().multiplyScalar(emitter.radius);
    } else {
      const r = 0.15;
      frame = new THREE.LineSegments(
        new THREE.BufferGeometry().setFromPoints([
          new THREE.Vector3(-r, 0, 0),
          new THREE.Vector3(r, 0, 0),
          new THREE.Vector3(0, -r, 0),
          new THREE.Vector3(0, r, 0),
          new THREE.Vector3(0, 0, -r),
          new THREE.Vector3(0, 0, r),
        ]),
        material,
      );
      size = new THREE.Vector3();
    }
    frame.position.set(cx, cy, cz);
    this.emitterFrame = frame;
    // The emitter's shadow on the ground: where it stands over the yard.
    const foot = frame.clone();
    foot.position.y = 0.01;
    foot.scale.y = 1e-3;
    (foot as THREE.Line).material = new THREE.LineBasicMaterial({
      color: 0x1f3f73,
      transparent: true,
      opacity: 0.35,
    });
    this.handles.centre.position.set(cx, cy, cz);
    this.handles.size.position.set(cx + size.x, cy + size.y, cz + size.z);
    this.handles.size.visible = emitter.shape !== 'point';
    this.gizmo.add(frame, foot, this.handles.centre, this.handles.size);
    this.sizeHandles();
    this.view.markDirty();
  }

  /** The handles keep about 7 px of radius on screen whatever the camera's distance. */
  private sizeHandles(): void {
    const camera = this.view.camera;
    const height = Math.max(1, this.view.size().height);
    const perPixel = (2 * Math.tan((camera.fov * Math.PI) / 360)) / height;
    for (const handle of Object.values(this.handles)) {
      const distance = camera.position.distanceTo(handle.position);
      handle.scale.setScalar((7 * perPixel * distance) / 0.07);
    }
  }

  /** The scene's air: streaks over the region the bodies fall through. */
  setAir(file: SceneFile): void {
    this.gusts = new GustDisplay(file.air);
    const [cx, cy, cz] = file.emitter.center;
    const [wx, , wz] = file.air.wind;
    const drift = Math.min(10, file.duration * 0.5);
    this.region = {
      centre: new THREE.Vector3(
        cx + wx * drift * 0.5,
        Math.max(1.5, cy / 2 + 0.5),
        cz + wz * drift * 0.5,
      ),
      half: new THREE.Vector3(
        6 + Math.abs(wx) * drift * 0.5,
        Math.max(1.5, cy / 2 + 1),
        6 + Math.abs(wz) * drift * 0.5,
      ),
    };
    for (let i = 0; i < STREAKS; i++) this.respawn(i, true);
    this.streaks.visible = this.gusts.moving;
    this.moveStreaks(0);
  }

  /** The objects of a run (null: none), one InstancedMesh per design. */
  setRun(run: SceneRun | null, file: SceneFile): void {
    for (const mesh of this.meshes) {
      mesh.geometry.dispose();
      (mesh.material as THREE.Material).dispose();
    }
    this.bodies.clear();
    this.meshes = [];
    this.poses = [];
    if (!run) {
      this.view.markDirty();
      return;
    }
    this.fps = file.fps;
    const counts = run.prepared.scene.designs.map(() => 0);
    for (const object of run.objects) {
      const frames = object.trajectory.frames;
      const pose = new Float32Array(frames.length * 7);
      frames.forEach((f, i) => {
        pose.set(f.position, i * 7);
        pose.set(f.orientation, i * 7 + 3);
      });
      this.poses.push({
        design: object.draw.design,
        slot: counts[object.draw.design]++,
        release: object.draw.release,
        scale: object.keys.body.meshScale,
        frames: frames.length,
        pose,
      });
    }
    // Software rendering: each design's mesh within its share of the triangle budget.
    const perBody = this.software
      ? Math.max(12, Math.floor(SOFTWARE_TRIANGLE_BUDGET / Math.max(1, run.objects.length)))
      : Infinity;
    this.meshes = run.prepared.meshes.map((mesh, j) => {
      const instanced = new THREE.InstancedMesh(
        geometryOf(mesh && withinTriangles(mesh, perBody)),
        new THREE.MeshStandardMaterial({
          color: DESIGN_COLOURS[j % DESIGN_COLOURS.length],
          roughness: 0.7,
          side: THREE.DoubleSide,
        }),
        Math.max(1, counts[j]),
      );
      instanced.count = counts[j];
      instanced.frustumCulled = false;
      instanced.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      instanced.userData.design = j;
      this.bodies.add(instanced);
      return instanced;
    });
    this.showTime(0);
  }

  /** Draw calls of the bodies (one per design). */
  get bodyDrawCalls(): number {
    return this.meshes.filter((m) => m.count > 0).length;
  }

  /** Poses every body at scene time t (hidden before its release, resting after its end). */
  showTime(t: number): void {
    const { matrix, position, quaternion, scale } = this;
    for (const p of this.poses) {
      const local = t - p.release;
      if (local < 0 || p.frames === 0) {
        matrix.makeScale(0, 0, 0);
      } else {
        const i = Math.min(p.frames - 1, Math.round(local * this.fps));
        const o = i * 7;
        const q = p.pose;
        position.set(q[o], q[o + 1], q[o + 2]);
        quaternion.set(q[o + 3], q[o + 4], q[o + 5], q[o + 6]);
        scale.setScalar(p.scale);
        matrix.compose(position, quaternion, scale);
      }
      this.meshes[p.design].setMatrixAt(p.slot, matrix);
    }
    for (const mesh of this.meshes) mesh.instanceMatrix.needsUpdate = true;
    this.moveStreaks(t);
    this.view.markDirty();
  }

  /** Frames the emitter (all of it) and where the bodies land. */
  frameAll(): void {
    this.sizeHandles();
    const box = new THREE.Box3();
    if (this.emitter) box.expandByPoint(new THREE.Vector3(...this.emitter.center));
    // The whole emitter (a disk's rim, a box's corners), so that its handles are in view.
    if (this.emitterFrame) box.union(new THREE.Box3().setFromObject(this.emitterFrame));
    for (const p of this.poses) {
      const o = (p.frames - 1) * 7;
      if (o >= 0) box.expandByPoint(new THREE.Vector3(p.pose[o], p.pose[o + 1], p.pose[o + 2]));
    }
    if (box.isEmpty()) return;
    box.expandByPoint(new THREE.Vector3(box.min.x, 0, box.min.z));
    const centre = box.getCenter(new THREE.Vector3());
    // The box's bounding sphere fits the narrower of the two fields of view.
    const radius = Math.max(1.5, box.getSize(new THREE.Vector3()).length() / 2);
    const camera = this.view.camera;
    const vertical = (camera.fov * Math.PI) / 360;
    const half = Math.min(vertical, Math.atan(Math.tan(vertical) * camera.aspect));
    this.controls.target.copy(centre);
    camera.position
      .copy(centre)
      .add(new THREE.Vector3(0.5, 0.3, 1).setLength(radius / Math.sin(half)));
    this.controls.update();
    this.view.markDirty();
  }

  private respawn(i: number, anywhere: boolean): void {
    const { centre, half } = this.region;
    const p = this.particles;
    const r = () => Math.random() * 2 - 1;
    p[i * 3] = centre.x + half.x * r();
    p[i * 3 + 1] = Math.max(0.05, centre.y + half.y * r());
    p[i * 3 + 2] = centre.z + half.z * r();
    if (!anywhere && this.gusts) {
      // On the upwind side, so the air keeps streaming in.
      const [wx, , wz] = [this.gustScratch[0], 0, this.gustScratch[2]];
      if (Math.abs(wx) >= Math.abs(wz)) p[i * 3] = centre.x - Math.sign(wx) * half.x;
      else p[i * 3 + 2] = centre.z - Math.sign(wz) * half.z;
    }
  }

  private readonly gustScratch = [0, 0, 0];

  /** Streaks carried by the wind from their last time to scene time t. */
  private moveStreaks(t: number): void {
    const gusts = this.gusts;
    if (!gusts || !gusts.moving) return;
    const dt = Math.max(-0.5, Math.min(0.5, t - this.streakTime));
    this.streakTime = t;
    const p = this.particles;
    const w = this.gustScratch;
    const out = this.streakGeometry.getAttribute('position') as THREE.BufferAttribute;
    const a = out.array as Float32Array;
    const { centre, half } = this.region;
    for (let i = 0; i < STREAKS; i++) {
      gusts.at(t, p[i * 3], p[i * 3 + 1], p[i * 3 + 2], w);
      p[i * 3] += w[0] * dt;
      p[i * 3 + 1] += w[1] * dt;
      p[i * 3 + 2] += w[2] * dt;
      if (
        Math.abs(p[i * 3] - centre.x) > half.x ||
        Math.abs(p[i * 3 + 2] - centre.z) > half.z ||
        p[i * 3 + 1] < 0.02 ||
        p[i * 3 + 1] > centre.y + half.y
      ) {
        this.respawn(i, false);
      }
      a[i * 6] = p[i * 3];
      a[i * 6 + 1] = p[i * 3 + 1];
      a[i * 6 + 2] = p[i * 3 + 2];
      a[i * 6 + 3] = p[i * 3] - w[0] * STREAK_SECONDS;
      a[i * 6 + 4] = p[i * 3 + 1] - w[1] * STREAK_SECONDS;
      a[i * 6 + 5] = p[i * 3 + 2] - w[2] * STREAK_SECONDS;
    }
    out.needsUpdate = true;
  }

  /** Screen position (CSS px in the container) of a handle. */
  handleScreen(handle: Handle): { x: number; y: number } {
    return this.view.toScreen(this.handles[handle].position);
  }

  /** The object whose body is under (x, y) (container CSS px), or null. */
  pick(x: number, y: number): number | null {
    const { width, height } = this.view.size();
    const ray = new THREE.Raycaster();
    ray.setFromCamera(
      new THREE.Vector2((x / width) * 2 - 1, 1 - (y / height) * 2),
      this.view.camera,
    );
    for (const mesh of this.meshes) mesh.computeBoundingSphere();
    const hit = ray.intersectObjects(this.meshes, false)[0];
    if (!hit || hit.instanceId === undefined) return null;
    const design = (hit.object as THREE.InstancedMesh).userData.design as number;
    const found = this.poses.findIndex((p) => p.design === design && p.slot === hit.instanceId);
    return found < 0 ? null : found;
  }

  /** Screen position of object i's body now (for the tests). */
  objectScreen(i: number): { x: number; y: number } | null {
    const p = this.poses[i];
    if (!p) return null;
    const m = new THREE.Matrix4();
    this.meshes[p.design].getMatrixAt(p.slot, m);
    return this.view.toScreen(new THREE.Vector3().setFromMatrixPosition(m));
  }

  /** The handle nearest to (x, y) within HANDLE_PICK_PX, if any. */
  private handleAt(x: number, y: number): Handle | null {
    let best: Handle | null = null;
    let nearest = HANDLE_PICK_PX;
    for (const name of ['centre', 'size'] as const) {
      if (!this.handles[name].visible || !this.emitter) continue;
      const s = this.handleScreen(name);
      const d = Math.hypot(s.x - x, s.y - y);
      if (d <= nearest) {
        nearest = d;
        best = name;
      }
    }
    return best;
  }

  /** Where the pointer's ray meets the horizontal plane through the handle dragged. */
  private onPlane(x: number, y: number): THREE.Vector3 | null {
    if (!this.emitter || !this.dragging) return null;
    const level = this.handles[this.dragging].position.y;
    const { width, height } = this.view.size();
    const ray = new THREE.Raycaster();
    ray.setFromCamera(
      new THREE.Vector2((x / width) * 2 - 1, 1 - (y / height) * 2),
      this.view.camera,
    );
    const plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), -level);
    const at = ray.ray.intersectPlane(plane, new THREE.Vector3());
    if (!at || at.distanceTo(ray.ray.origin) > 200) return null;
    return at;
  }

  private dragged(x: number, y: number): Emitter | null {
    const e = this.emitter;
    const at = this.onPlane(x, y);
    if (!e || !at || !this.dragging) return null;
    const round = (v: number) => Math.round(v * 100) / 100;
    if (this.dragging === 'centre') {
      return { ...e, center: [round(at.x), e.center[1], round(at.z)] } as Emitter;
    }
    const dx = Math.abs(at.x - e.center[0]);
    const dz = Math.abs(at.z - e.center[2]);
    if (e.shape === 'box') return { ...e, size: [round(2 * dx), e.size[1], round(2 * dz)] };
    if (e.shape === 'disk') return { ...e, radius: round(Math.hypot(dx, dz)) };
    return null;
  }

  private installPointer(): void {
    const el = this.container;
    let down: { x: number; y: number } | null = null;
    const local = (e: PointerEvent) => {
      const r = el.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top };
    };
    // Capture phase on the container: a handle's drag is taken before the orbit controls see it.
    el.addEventListener(
      'pointerdown',
      (e) => {
        if (e.button !== 0) return;
        const p = local(e);
        down = p;
        const handle = this.handleAt(p.x, p.y);
        if (!handle) return;
        e.stopPropagation();
        e.preventDefault();
        this.dragging = handle;
        el.setPointerCapture(e.pointerId);
      },
      { capture: true },
    );
    el.addEventListener('pointermove', (e) => {
      if (!this.dragging) return;
      const next = this.dragged(local(e).x, local(e).y);
      if (next) this.onEmitterDrag?.(next, false);
    });
    el.addEventListener('pointerup', (e) => {
      const p = local(e);
      if (this.dragging) {
        const next = this.dragged(p.x, p.y);
        this.dragging = null;
        if (el.hasPointerCapture(e.pointerId)) el.releasePointerCapture(e.pointerId);
        if (next) this.onEmitterDrag?.(next, true);
        else if (this.emitter) this.onEmitterDrag?.(this.emitter, true);
        return;
      }
      if (down && Math.hypot(p.x - down.x, p.y - down.y) < 4) this.onPick?.(this.pick(p.x, p.y));
      down = null;
    });
  }
}

/**
 * The horizontal direction of the wind (+x without one), a standing disk's normal as the
 * objects are drawn in it (emitter.ts diskNormal), and the one across it.
 */
function horizontalAcross(wind: readonly number[]): { normal: THREE.Vector3; side: THREE.Vector3 } {
  const [nx, nz] = diskNormal(wind);
  return { normal: new THREE.Vector3(nx, 0, nz), side: new THREE.Vector3(-nz, 0, nx) };
}

/** A design's mesh as three.js geometry (a 3 cm octahedron without one). */
function geometryOf(mesh: TriangleMesh | null): THREE.BufferGeometry {
  if (!mesh) return new THREE.OctahedronGeometry(0.03);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(mesh.vertices), 3));
  g.setIndex(Array.from(mesh.triangles));
  g.computeVertexNormals();
  return g;
}
