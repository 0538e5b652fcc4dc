// Metamodules drawn as their hemispheres (the project's one hemisphere solid, from
// GET /api/meshes): outer hemispheres in a darker shade of the metamodule's colour than the
// inner ones, so the two halves of each module cube and the joints between them show.

import * as THREE from "three";

export class RobotLayer {
  constructor(view, meshes) {
    this.view = view;
    this.group = view.robots;
    this.geometries = {};
    for (const [name, m] of Object.entries(meshes.hemispheres)) {
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(m.vertices, 3));
      g.setIndex(m.faces);
      this.geometries[name] = g.toNonIndexed();
      this.geometries[name].computeVertexNormals();
    }
    this.parts = {};
  }
  clear() {
    this.view.invalidate();
    for (const o of this.group.children) o.traverse((c) => { if (c.material) c.material.dispose(); });
    this.group.clear();
    this.parts = {};
  }
  // One metamodule per id; names like "A/outer0" pick the hemisphere's mesh.
  create(ids, names, colourOf) {
    this.view.invalidate();
    this.clear();
    for (const id of ids) {
      const base = new THREE.Color(colourOf(id));
      const outer = new THREE.MeshStandardMaterial({ color: base.clone().multiplyScalar(0.72), roughness: 0.45 });
      const inner = new THREE.MeshStandardMaterial({ color: base, roughness: 0.45 });
      this.parts[id] = names.map((n) => {
        const hemi = n.split("/")[1];
        const mesh = new THREE.Mesh(this.geometries[hemi], hemi.startsWith("outer") ? outer : inner);
        mesh.castShadow = mesh.receiveShadow = true;
        this.group.add(mesh);
        return mesh;
      });
    }
  }
  setPoses(id, poses) {
    this.view.invalidate();
    this.parts[id].forEach((mesh, h) => {
      const p = poses[h];
      mesh.position.set(p[0], p[1], p[2]);
      mesh.quaternion.set(p[3], p[4], p[5], p[6]);
    });
  }
  // Faint outlines of the goal's cells (where the seeds are).
  outline(cells) {
    this.view.invalidate();
    const edges = new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1));
    const mat = new THREE.LineBasicMaterial({ color: 0x6b7280, transparent: true, opacity: 0.35 });
    for (const c of cells) {
      const l = new THREE.LineSegments(edges, mat);
      l.position.set(...c);
      this.group.add(l);
    }
  }
}
