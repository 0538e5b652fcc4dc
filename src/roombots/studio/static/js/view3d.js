// The 3D view (three.js, z up, 1 unit = one 110 mm cell, cell centres on integers, the floor
// at z = -0.5): the voxel editor with its floor connectors, plan colours and seeding-order
// badges, and the metamodules of a replay drawn as their hemispheres.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { key } from "./model.js";

const MAX_CELLS = 1024;
const MAX_PORTS = 4096;

export function hasWebGL() {
  try {
    const c = document.createElement("canvas");
    return !!(window.WebGLRenderingContext && (c.getContext("webgl2") || c.getContext("webgl")));
  } catch (e) { return false; }
}

function badgeTexture(text, colour) {
  const c = document.createElement("canvas");
  c.width = c.height = 128;
  const g = c.getContext("2d");
  g.beginPath(); g.arc(64, 64, 56, 0, 2 * Math.PI);
  g.fillStyle = colour; g.fill();
  g.lineWidth = 8; g.strokeStyle = "#ffffff"; g.stroke();
  g.fillStyle = "#111"; g.font = "bold 64px sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
  g.fillText(text, 64, 68);
  const t = new THREE.CanvasTexture(c);
  t.colorSpace = THREE.SRGBColorSpace;
  return t;
}

export class View3D {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.1, 500);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this._lights();
    this.floor = new THREE.Group();
    this.scene.add(this.floor);
    const box = new THREE.BoxGeometry(0.96, 0.96, 0.96);
    this.voxels = new THREE.InstancedMesh(box, new THREE.MeshStandardMaterial({ roughness: 0.55, metalness: 0.05 }), MAX_CELLS);
    this.voxels.castShadow = this.voxels.receiveShadow = true;
    this.voxels.count = 0;
    this.voxelCells = [];
    this.scene.add(this.voxels);
    this.ghost = new THREE.Mesh(box, new THREE.MeshBasicMaterial({ color: 0xf2a65a, transparent: true, opacity: 0.35, depthWrite: false }));
    this.ghost.visible = false;
    this.scene.add(this.ghost);
    this.layerPlane = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshBasicMaterial({ color: 0x4fb3bf, transparent: true, opacity: 0.08, depthWrite: false, side: THREE.DoubleSide }));
    this.scene.add(this.layerPlane);
    this.badges = new THREE.Group();
    this.scene.add(this.badges);
    this.robots = new THREE.Group();
    this.scene.add(this.robots);
    this.raycaster = new THREE.Raycaster();
    this.floorPlane = new THREE.Plane(new THREE.Vector3(0, 0, 1), 0.5);
    this.mode = "add";
    this.editable = true;
    this.onPick = null;          // (cell, action) => void
    this.overlays = [];          // {element, point: Vector3}
    this._pointer();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.dirty = true;
    this.controls.addEventListener("change", () => this.invalidate());
    this.renderer.setAnimationLoop(() => this._frame());
  }

  _lights() {
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8577, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(-8, -12, 20);
    sun.castShadow = true;
    sun.shadow.mapSize.set(2048, 2048);
    const s = sun.shadow.camera;
    s.left = s.bottom = -25; s.right = s.top = 25; s.near = 1; s.far = 80;
    this.sun = sun;
    this.scene.add(sun, sun.target);
  }

  resize() {
    this.dirty = true;
    const w = this.container.clientWidth || 1;
    const h = this.container.clientHeight || 1;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // The floor: a slab, the grid lines between cells and one connector (a 4-finger ACM plate)
  // under every floor cell of the extent.
  setFloor(min, max) {
    this.dirty = true;
    this.floor.clear();
    const nx = max[0] - min[0] + 1;
    const ny = max[1] - min[1] + 1;
    const cx = (min[0] + max[0]) / 2;
    const cy = (min[1] + max[1]) / 2;
    const slab = new THREE.Mesh(new THREE.BoxGeometry(nx, ny, 0.08), new THREE.MeshStandardMaterial({ color: 0xe9e4da, roughness: 0.9 }));
    slab.position.set(cx, cy, -0.54);
    slab.receiveShadow = true;
    this.floor.add(slab);
    const pts = [];
    for (let i = 0; i <= nx; i++) pts.push(min[0] - 0.5 + i, min[1] - 0.5, -0.499, min[0] - 0.5 + i, max[1] + 0.5, -0.499);
    for (let j = 0; j <= ny; j++) pts.push(min[0] - 0.5, min[1] - 0.5 + j, -0.499, max[0] + 0.5, min[1] - 0.5 + j, -0.499);
    const lines = new THREE.BufferGeometry();
    lines.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
    this.floor.add(new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ color: 0xb7b0a3 })));
    const n = Math.min(MAX_PORTS, nx * ny);
    const plate = new THREE.InstancedMesh(new THREE.CylinderGeometry(0.28, 0.28, 0.03, 24).rotateX(Math.PI / 2),
      new THREE.MeshStandardMaterial({ color: 0x7d8593, roughness: 0.4, metalness: 0.4 }), n);
    const finger = new THREE.InstancedMesh(new THREE.BoxGeometry(0.09, 0.09, 0.05),
      new THREE.MeshStandardMaterial({ color: 0x3c424d, roughness: 0.5 }), 4 * n);
    const m = new THREE.Matrix4();
    let k = 0;
    for (let i = 0; i < nx && k < n; i++) {
      for (let j = 0; j < ny && k < n; j++, k++) {
        const x = min[0] + i, y = min[1] + j;
        plate.setMatrixAt(k, m.makeTranslation(x, y, -0.49));
        for (let f = 0; f < 4; f++) {
          const a = f * Math.PI / 2 + Math.PI / 4;
          finger.setMatrixAt(4 * k + f, m.makeTranslation(x + 0.17 * Math.cos(a), y + 0.17 * Math.sin(a), -0.47));
        }
      }
    }
    plate.count = k; finger.count = 4 * k;
    plate.receiveShadow = finger.receiveShadow = true;
    this.floor.add(plate, finger);
    this.ports = k;
  }

  // Point the camera at the box min..max (cells) from the front right, above.
  frame(min, max) {
    this.dirty = true;
    const c = new THREE.Vector3((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, Math.max(0, (max[2] - 1) / 2));
    const span = Math.max(max[0] - min[0], max[1] - min[1], 2 * (max[2] + 1));
    const r = span > 12 ? 0.8 * span : Math.max(6.5, 1.15 * span);
    this.controls.target.copy(c);
    this.camera.position.set(c.x + 0.75 * r, c.y - 1.35 * r, c.z + 1.0 * r);
    this.sun.target.position.copy(c);
    this.controls.update();
  }

  setLayer(z, min, max) {
    this.dirty = true;
    const nx = max[0] - min[0] + 1, ny = max[1] - min[1] + 1;
    this.layerPlane.scale.set(nx, ny, 1);
    this.layerPlane.position.set((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, z - 0.5 + 0.002);
  }

  // Voxels: cells with a colour each (colourOf(cell) -> css colour).
  setCells(cells, colourOf) {
    this.dirty = true;
    const m = new THREE.Matrix4();
    const col = new THREE.Color();
    this.voxelCells = cells.slice(0, MAX_CELLS);
    this.voxels.count = this.voxelCells.length;
    this.voxelCells.forEach((c, i) => {
      this.voxels.setMatrixAt(i, m.makeTranslation(c[0], c[1], c[2]));
      this.voxels.setColorAt(i, col.set(colourOf(c)));
    });
    this.voxels.instanceMatrix.needsUpdate = true;
    if (this.voxels.instanceColor) this.voxels.instanceColor.needsUpdate = true;
    this.voxels.computeBoundingSphere();
  }

  // The colour each drawn voxel really has, read back from the instanced mesh ("x,y,z" -> #hex).
  drawnColours() {
    const out = {};
    const col = new THREE.Color();
    this.voxelCells.forEach((c, i) => { this.voxels.getColorAt(i, col); out[key(c)] = "#" + col.getHexString(); });
    return out;
  }

  // Seeding-order badges: [{text, colour, point: [x, y, z]}].
  setBadges(items) {
    this.dirty = true;
    for (const b of this.badges.children) { b.material.map.dispose(); b.material.dispose(); }
    this.badges.clear();
    for (const it of items) {
      const s = new THREE.Sprite(new THREE.SpriteMaterial({ map: badgeTexture(it.text, it.colour), depthTest: false }));
      s.position.set(...it.point);
      s.scale.set(0.62, 0.62, 1);
      s.renderOrder = 10;
      this.badges.add(s);
    }
  }

  // An HTML element kept next to a 3D point (the refusal reason next to its cells).
  pin(element, point) {
    this.dirty = true;
    this.overlays = element ? [{ element, point: new THREE.Vector3(...point) }] : [];
  }

  _pointer() {
    const el = this.renderer.domElement;
    let down = null;
    el.addEventListener("pointerdown", (e) => { down = [e.clientX, e.clientY]; });
    el.addEventListener("pointermove", (e) => this._hover(e));
    el.addEventListener("pointerleave", () => { this.ghost.visible = false; this.dirty = true; });
    el.addEventListener("pointerup", (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4 || e.button !== 0) return;
      const hit = this._target(e);
      if (hit && this.onPick && this.editable) this.onPick(hit.cell, hit.action);
    });
  }

  _target(e) {
    const r = this.renderer.domElement.getBoundingClientRect();
    const p = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(p, this.camera);
    const remove = this.mode === "remove" || e.shiftKey;
    const hits = this.voxels.count ? this.raycaster.intersectObject(this.voxels) : [];
    if (hits.length) {
      const c = this.voxelCells[hits[0].instanceId];
      if (remove) return { cell: c, action: "remove" };
      const n = hits[0].face.normal;
      return { cell: [c[0] + Math.round(n.x), c[1] + Math.round(n.y), c[2] + Math.round(n.z)], action: "add" };
    }
    const q = new THREE.Vector3();
    if (!remove && this.raycaster.ray.intersectPlane(this.floorPlane, q)) {
      return { cell: [Math.round(q.x), Math.round(q.y), 0], action: "add" };
    }
    return null;
  }

  _hover(e) {
    const hit = this.editable ? this._target(e) : null;
    this.ghost.visible = !!hit && hit.action === "add" && hit.cell[2] >= 0;
    if (this.ghost.visible) this.ghost.position.set(...hit.cell);
    this.dirty = true;
  }

  // Client coordinates of a 3D point (for tests and overlays).
  clientPoint(point) {
    const v = new THREE.Vector3(...point).project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height];
  }

  // Draw again at the next frame (the view renders only when something changed).
  invalidate() { this.dirty = true; }

  _frame() {
    if (!this.editable && this.ghost.visible) { this.ghost.visible = false; this.dirty = true; }
    const moved = this.controls.update();
    if (!moved && !this.dirty) return;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    for (const o of this.overlays) {
      const [x, y] = this.clientPoint(o.point.toArray());
      o.element.style.left = `${x - r.left + 18}px`;
      o.element.style.top = `${y - r.top - 20}px`;
    }
  }
}
