// The stage: every figure drawn as segments (cylinders) and joint spheres on a floor grid,
// with the room's axes, the supports on the floor, the contacts (a mark and a line to what is
// touched), the centre of gravity and its projection. Room coordinates (X forward, Y left,
// Z up, metres; docs/outputs.md) map to three.js's Y-up axes as in the glTF export:
// room (x, y, z) -> three (y, z, x).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export function toThree([x, y, z]) { return new THREE.Vector3(y, z, x); }

const COLOURS = [0xcc5c1f, 0x1f6bcc, 0x339e40, 0x9e389e];
const UP = new THREE.Vector3(0, 1, 0);

function roomAxes() {
  const group = new THREE.Group();
  const axes = [[[1, 0, 0], 0xd03030, 'X'], [[0, 1, 0], 0x30a030, 'Y'], [[0, 0, 1], 0x3050d0, 'Z']];
  for (const [dir, colour] of axes) {
    group.add(new THREE.ArrowHelper(toThree(dir), new THREE.Vector3(), 0.5, colour, 0.08, 0.04));
  }
  return group;
}

/// One figure's meshes.
// Shared by every figure: a unit cylinder (scaled to each segment's length) and a sphere.
const SEGMENT = new THREE.CylinderGeometry(0.018, 0.018, 1, 10);
const JOINT = new THREE.SphereGeometry(0.028, 12, 8);
const JOINT_MATERIAL = new THREE.MeshStandardMaterial({ color: 0x333333, roughness: 0.5 });

class FigureView {
  constructor(scene, segments, colour) {
    this.group = new THREE.Group();
    scene.add(this.group);
    const body = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.7 });
    const joint = JOINT_MATERIAL;
    this.segments = segments.map(([name, proximal, distal]) => {
      const mesh = new THREE.Mesh(SEGMENT, body);
      mesh.name = name;
      this.group.add(mesh);
      return { mesh, proximal, distal };
    });
    this.joints = new Map();
    const names = new Set(segments.flatMap(([, p, d]) => [p, d]));
    for (const n of names) {
      const sphere = new THREE.Mesh(JOINT, joint);
      sphere.name = n;
      this.group.add(sphere);
      this.joints.set(n, sphere);
    }
    this.cog = new THREE.Mesh(new THREE.SphereGeometry(0.035, 16, 10),
                              new THREE.MeshStandardMaterial({ color: 0xe0b000 }));
    this.cogFloor = new THREE.Mesh(new THREE.RingGeometry(0.03, 0.05, 24),
                                   new THREE.MeshBasicMaterial({ color: 0xe0b000, side: THREE.DoubleSide }));
    this.cogFloor.rotation.x = -Math.PI / 2;
    this.cogLine = line(0xe0b000);
    this.group.add(this.cog, this.cogFloor, this.cogLine);
    this.marks = new THREE.Group();
    this.group.add(this.marks);
  }

  show(figure, allFigures) {
    const at = (name) => figure.joints[name] && toThree(figure.joints[name]);
    for (const s of this.segments) {
      const a = at(s.proximal);
      const b = at(s.distal);
      const length = a.distanceTo(b);
      s.mesh.visible = length > 1e-6;
      if (!s.mesh.visible) continue;
      s.mesh.position.copy(a).lerp(b, 0.5);
      s.mesh.scale.set(1, length, 1);
      s.mesh.quaternion.setFromUnitVectors(UP, b.clone().sub(a).normalize());
    }
    for (const [name, sphere] of this.joints) sphere.position.copy(at(name));
    const cog = at('center_of_gravity');
    this.cog.position.copy(cog);
    this.cogFloor.position.set(cog.x, 0.002, cog.z);
    setLine(this.cogLine, cog, new THREE.Vector3(cog.x, 0, cog.z));
    for (const m of this.marks.children) m.geometry.dispose();
    this.marks.clear();
    for (const support of figure.supports ?? []) {
      const p = at(support.split(':')[0]);
      if (!p) continue;
      const ring = new THREE.Mesh(new THREE.CircleGeometry(0.06, 24),
                                  new THREE.MeshBasicMaterial({ color: 0x2a8f4a, side: THREE.DoubleSide }));
      ring.rotation.x = -Math.PI / 2;
      ring.position.set(p.x, 0.001, p.z);
      this.marks.add(ring);
    }
    for (const contact of figure.contacts ?? []) {
      const [first, second] = contact.split(' - ').map((place) => placeOf(place, allFigures));
      if (!first) continue;
      const mark = new THREE.Mesh(new THREE.SphereGeometry(0.045, 12, 8),
                                  new THREE.MeshBasicMaterial({ color: 0xff2060, wireframe: true }));
      mark.position.copy(first);
      this.marks.add(mark);
      if (second) {
        const l = line(0xff2060);
        setLine(l, first, second);
        this.marks.add(l);
      }
    }
  }
}

function line(colour) {
  const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
  return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour }));
}

function setLine(l, a, b) {
  l.geometry.setFromPoints([a, b]);
}

/// "figure joint" -> that joint's position; an object of the room (a barre) -> null.
function placeOf(place, allFigures) {
  const [figure, joint] = place.split(' ');
  const f = allFigures[figure];
  return f && f.joints[joint] ? toThree(f.joints[joint]) : null;
}

export class Stage {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf7f6f2);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
    this.camera.position.set(2.6, 1.9, 3.2);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 0.9, 0.3);
    this.controls.update();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x888866, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(3, 6, 4);
    this.scene.add(sun);
    this.scene.add(new THREE.GridHelper(10, 20, 0x999999, 0xcccccc));
    this.scene.add(roomAxes());
    this.figures = [];
    this.controls.addEventListener('change', () => this.render());
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  /// A new run: its figures' names (score order) and the body's segments.
  setFigures(names, segments) {
    const key = JSON.stringify([names, segments]);
    if (key === this.key) return;  // the same figures as the last run: kept
    this.key = key;
    for (const f of this.figures) this.scene.remove(f.group);
    this.names = names;
    this.figures = names.map((_, i) => new FigureView(this.scene, segments, COLOURS[i % COLOURS.length]));
  }

  /// Draws one frame (a line of the frames file, docs/outputs.md).
  show(frame) {
    const all = frame.figures ?? { [frame.figure]: frame };
    this.names.forEach((name, i) => { if (all[name]) this.figures[i].show(all[name], all); });
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }
}
