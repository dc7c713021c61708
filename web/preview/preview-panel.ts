// The preview: the body at the playhead of its fall over a ground plane with soft shadows,
// the centre-of-mass trail, faint ghosts of earlier poses, the wind at the body, and a camera
// that frames or follows. Drawn by the stage's one renderer in the panel's rectangle; the
// trail, the path travelled and the ghosts are rewritten in place on every new fall.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { FRAME_STRIDE as STRIDE } from '../design/trajectory.js';
import type { BodyShape } from '../render/body-geometry.js';
import { PolylineBuffer, WidePolylineBuffer } from '../render/line-buffers.js';
import type { Stage } from '../render/stage.js';
import type { View } from '../render/view.js';
import type { PackedTrajectory } from '../design/view-model.js';
import type { WindSource } from './wind-indicator.js';
import { WindIndicator } from './wind-indicator.js';

/** Seconds between two ghosts of the body along the fall. */
const GHOST_INTERVAL = 0.2;
const MAX_GHOSTS = 60;
/**
 * The followed body's camera keeps about this many seconds of the fall in view (the ghosts
 * before and after the body show how it moves), at 7 to 25 body radii (0.3 … 30 m).
 */
const FOLLOW_SECONDS = 0.5;
const FOLLOW_RADII = { min: 7, max: 25 };
/** Width of the path travelled so far, CSS pixels (a 1-pixel line is lost on a small body). */
const TRAVELLED_WIDTH = 3;

export class PreviewPanel {
  readonly view: View;
  follow = true;
  showGhosts = true;
  private readonly controls: OrbitControls;
  private readonly sun: THREE.DirectionalLight;
  private readonly trail: PolylineBuffer;
  private readonly travelled: WidePolylineBuffer;
  /** Earlier poses: one instanced mesh of the body, its instances rewritten per fall. */
  private readonly ghosts: THREE.InstancedMesh;
  private readonly bodyPivot = new THREE.Group();
  private readonly body: THREE.Mesh;
  private readonly shadowBlob: THREE.Mesh;
  private readonly wind: WindIndicator;
  /** The stand-in drawn for a design without a mesh. */
  private readonly point = new THREE.SphereGeometry(0.02, 16, 8);
  private geometry: THREE.BufferGeometry = this.point;
  private trajectory: PackedTrajectory | null = null;
  private lastFramed = '';
  private readonly summaryBox: HTMLDivElement;

  constructor(container: HTMLElement, stage: Stage) {
    container.classList.add('preview-view');
    this.view = stage.createView(container, { background: '#c9d5e2', fov: 40 });
    this.summaryBox = document.createElement('div');
    this.summaryBox.className = 'fall-summary';
    container.append(this.summaryBox);
    const scene = this.view.scene;
    scene.fog = new THREE.Fog('#c9d5e2', 8, 30);

    scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x8a7f6a, 1.4));
    this.sun = new THREE.DirectionalLight(0xffffff, 2.4);
    this.sun.position.set(1.5, 6, 2.5);
    this.sun.castShadow = true;
    const mapSize = stage.software ? 1024 : 2048;
    this.sun.shadow.mapSize.set(mapSize, mapSize);
    this.sun.shadow.radius = 4;
    this.sun.shadow.bias = -0.0005;
    const shadowCamera = this.sun.shadow.camera;
    shadowCamera.left = shadowCamera.bottom = -2.5;
    shadowCamera.right = shadowCamera.top = 2.5;
    shadowCamera.near = 0.5;
    shadowCamera.far = 20;
    scene.add(this.sun, this.sun.target);

    // Lambert shading throughout (the surfaces are matte: the rough standard material they had
    // looked the same): its programs compile several times faster in software WebGL, where
    // they are most of the first frame's wait.
    const ground = new THREE.Mesh(
      new THREE.PlaneGeometry(60, 60),
      new THREE.MeshLambertMaterial({ color: 0xe4ddcf }),
    );
    ground.rotation.x = -Math.PI / 2;
    ground.receiveShadow = true;
    scene.add(ground);
    const grid = new THREE.GridHelper(10, 20, 0x9c9384, 0xbdb5a6);
    grid.position.y = 0.001;
    scene.add(grid);

    // A soft dark disc under the body: where it will land reads even when the shadow is tiny.
    this.shadowBlob = new THREE.Mesh(
      new THREE.CircleGeometry(1, 32),
      new THREE.MeshBasicMaterial({
        color: 0x000000,
        transparent: true,
        opacity: 0.12,
        depthWrite: false,
      }),
    );
    this.shadowBlob.rotation.x = -Math.PI / 2;
    this.shadowBlob.position.y = 0.002;
    scene.add(this.shadowBlob);

    this.trail = new PolylineBuffer(
      new THREE.LineBasicMaterial({ color: 0x5a6b85, transparent: true, opacity: 0.45 }),
    );
    this.travelled = new WidePolylineBuffer(
      new LineMaterial({ color: 0xd1401f, linewidth: TRAVELLED_WIDTH }),
    );
    this.ghosts = new THREE.InstancedMesh(
      this.geometry,
      new THREE.MeshLambertMaterial({
        color: 0x8d6e52,
        transparent: true,
        opacity: 0.22,
        depthWrite: false,
        side: THREE.DoubleSide,
      }),
      MAX_GHOSTS,
    );
    this.ghosts.count = 0;
    this.ghosts.frustumCulled = false;
    this.body = new THREE.Mesh(
      this.geometry,
      new THREE.MeshLambertMaterial({ color: 0xc8731f, side: THREE.DoubleSide }),
    );
    this.body.castShadow = true;
    this.bodyPivot.add(this.body);
    this.wind = new WindIndicator();
    scene.add(this.trail.line, this.travelled.line, this.ghosts, this.bodyPivot, this.wind.object);

    this.view.camera.position.set(2.2, 1.6, 3.2);
    this.controls = new OrbitControls(this.view.camera, this.view.surface);
    this.controls.target.set(0, 1, 0);
    this.controls.maxPolarAngle = Math.PI / 2 - 0.02;
    this.controls.addEventListener('change', () => this.view.markDirty());
    this.controls.update();
  }

  /** The design's body (its geometry shared with the hedgehogs), or a dot without a mesh. */
  setBody(body: BodyShape | null): void {
    this.geometry = body?.geometry ?? this.point;
    this.body.geometry = this.ghosts.geometry = this.geometry;
    const r = this.geometry.boundingSphere?.radius ?? 0.05;
    this.shadowBlob.scale.setScalar(Math.max(0.02, r * 0.8));
    this.wind.setBodyRadius(r);
    this.lastFramed = '';
  }

  /** Where the wind indicator reads the wind at the body (steady now; gusts next). */
  setWind(source: WindSource): void {
    this.wind.setSource(source);
    this.view.markDirty();
  }

  setTrajectory(trajectory: PackedTrajectory, playheadFrame: number): void {
    this.trajectory = trajectory;
    const f = trajectory.frames;
    const position = (i: number, out: Float32Array | number[], at: number) => {
      for (let k = 0; k < 3; k++) out[at + k] = f[i * STRIDE + 1 + k];
    };
    this.trail.set(trajectory.frameCount, position);
    this.travelled.set(trajectory.frameCount, position);
    this.placeGhosts();
    this.frameFall();
    this.showFrame(playheadFrame);
  }

  /** Poses the body at frame `index` of the fall. */
  showFrame(index: number): void {
    const t = this.trajectory;
    if (!t || t.frameCount === 0) return;
    const i = Math.max(0, Math.min(t.frameCount - 1, index));
    const f = t.frames;
    const o = i * STRIDE;
    this.bodyPivot.position.set(f[o + 1], f[o + 2], f[o + 3]);
    this.bodyPivot.quaternion.set(f[o + 4], f[o + 5], f[o + 6], f[o + 7]);
    this.shadowBlob.position.set(f[o + 1], 0.002, f[o + 3]);
    this.travelled.show(i); // segments up to frame i
    this.wind.show(t, i);
    if (this.follow) {
      const delta = this.bodyPivot.position.clone().sub(this.controls.target);
      this.controls.target.add(delta);
      this.view.camera.position.add(delta);
      this.controls.update();
    }
    this.view.markDirty();
  }

  /** The camera's orbit controls (explore's "Draw path" suspends them while a path is drawn). */
  get orbit(): OrbitControls {
    return this.controls;
  }

  setFollow(follow: boolean): void {
    this.follow = follow;
    if (follow) {
      const offset = this.view.camera.position.clone().sub(this.controls.target);
      offset.setLength(this.followDistance());
      this.controls.target.copy(this.bodyPivot.position);
      this.view.camera.position.copy(this.bodyPivot.position).add(offset);
      this.controls.update();
    } else {
      this.frameFall();
    }
    this.view.markDirty();
  }

  private followDistance(): number {
    const r = this.geometry.boundingSphere?.radius ?? 0.05;
    const t = this.trajectory;
    let path = 0;
    for (let i = 1; t && i < t.frameCount; i++) {
      const a = (i - 1) * STRIDE;
      const b = i * STRIDE;
      const f = t.frames;
      path += Math.hypot(f[b + 1] - f[a + 1], f[b + 2] - f[a + 2], f[b + 3] - f[a + 3]);
    }
    const seconds = t && t.frameCount > 1 ? (t.frameCount - 1) / t.fps : 1;
    const span = (path / seconds) * FOLLOW_SECONDS;
    const distance = span / (2 * Math.tan((this.view.camera.fov * Math.PI) / 360));
    const radii = Math.max(FOLLOW_RADII.min * r, Math.min(FOLLOW_RADII.max * r, distance));
    return Math.max(0.3, Math.min(30, radii));
  }

  /** A one-line description of the fall (its length and how it ended). */
  summary(text: string): void {
    this.summaryBox.textContent = text;
  }

  setGhosts(show: boolean): void {
    this.showGhosts = show;
    this.ghosts.visible = show;
    this.view.markDirty();
  }

  /**
   * Aims the camera once per design (later trajectories keep the user's camera): close behind
   * the body where it follows, else framing the whole fall. The sun's shadow box goes along.
   */
  private frameFall(): void {
    const t = this.trajectory;
    if (!t || t.frameCount === 0) return;
    const box = new THREE.Box3();
    const p = new THREE.Vector3();
    for (let i = 0; i < t.frameCount; i++) {
      box.expandByPoint(
        p.set(t.frames[i * STRIDE + 1], t.frames[i * STRIDE + 2], t.frames[i * STRIDE + 3]),
      );
    }
    box.expandByPoint(p.set(box.min.x, 0, box.min.z));
    const centre = box.getCenter(new THREE.Vector3());
    this.sun.position.set(centre.x + 1.5, 6, centre.z + 2.5);
    this.sun.target.position.set(centre.x, 0, centre.z);
    const key = `${this.geometry.uuid}/${this.follow}`;
    if (key === this.lastFramed) return;
    this.lastFramed = key;
    if (this.follow) {
      const start = p.set(t.frames[1], t.frames[2], t.frames[3]);
      this.controls.target.copy(start);
      this.view.camera.position
        .copy(start)
        .add(new THREE.Vector3(0.5, 0.28, 1).setLength(this.followDistance()));
    } else {
      const size = box.getSize(new THREE.Vector3());
      const extent = Math.max(size.y, size.x, size.z, 0.5);
      const distance = (extent * 0.62) / Math.tan((this.view.camera.fov * Math.PI) / 360);
      this.controls.target.copy(centre);
      this.view.camera.position
        .copy(centre)
        .add(new THREE.Vector3(0.55, 0.25, 1).setLength(distance));
    }
    this.controls.update();
  }

  private placeGhosts(): void {
    const t = this.trajectory;
    this.ghosts.count = 0;
    if (!t || t.frameCount === 0) return;
    const step = Math.max(1, Math.round(GHOST_INTERVAL * t.fps));
    const count = Math.min(MAX_GHOSTS, Math.floor((t.frameCount - 1) / step) + 1);
    const stride = Math.max(step, Math.ceil(t.frameCount / count));
    const position = new THREE.Vector3();
    const quaternion = new THREE.Quaternion();
    const unit = new THREE.Vector3(1, 1, 1);
    const matrix = new THREE.Matrix4();
    let n = 0;
    for (let i = 0; i < t.frameCount && n < MAX_GHOSTS; i += stride) {
      const f = t.frames;
      const o = i * STRIDE;
      position.set(f[o + 1], f[o + 2], f[o + 3]);
      quaternion.set(f[o + 4], f[o + 5], f[o + 6], f[o + 7]);
      this.ghosts.setMatrixAt(n++, matrix.compose(position, quaternion, unit));
    }
    this.ghosts.count = n;
    this.ghosts.instanceMatrix.clearUpdateRanges();
    this.ghosts.instanceMatrix.addUpdateRange(0, 16 * n);
    this.ghosts.instanceMatrix.needsUpdate = true;
  }
}
