import { describe, expect, test } from 'vitest';
import { Box3, Mesh, type BufferGeometry, type Group } from 'three';
import { createAircraft, createArrow, createAxes } from '../../../src/scene/model';

const meshes = (root: Group): Mesh[] => {
  const found: Mesh[] = [];
  root.traverse((o) => void ((o as Mesh).isMesh && found.push(o as Mesh)));
  return found;
};

const bounds = (geometry: BufferGeometry): Box3 => {
  geometry.computeBoundingBox();
  return geometry.boundingBox!;
};

describe('scene pieces: one draw call where one material serves', () => {
  test('createArrow is one mesh from the origin to its tip along +Y, head three times as wide as the shaft', () => {
    const arrow = createArrow(1.5, 0xff0000, 0.02);
    const [mesh, ...rest] = meshes(arrow);
    expect(rest).toHaveLength(0);
    const box = bounds(mesh!.geometry);
    expect(box.min.y).toBeCloseTo(0, 6);
    expect(box.max.y).toBeCloseTo(1.5, 6);
    const position = mesh!.geometry.getAttribute('position');
    let widest = 0;
    for (let i = 0; i < position.count; i++) widest = Math.max(widest, Math.hypot(position.getX(i), position.getZ(i)));
    expect(widest).toBeCloseTo(0.06, 6); // positions are float32 // the head's radius, 3 × 0.02
    expect(box.max.x).toBeLessThanOrEqual(0.06 + 1e-6);
    // Shaft and head both kept: the shaft's 10 segments and the head's 14 make more vertices than either alone.
    expect(mesh!.geometry.getAttribute('position').count).toBeGreaterThan(100);
    expect(mesh!.geometry.getAttribute('normal').count).toBe(mesh!.geometry.getAttribute('position').count);
  });

  test('createAxes: three arrows on one shared geometry, along +X, +Y and +Z', () => {
    const axes = createAxes(1.6, { letters: false });
    const arrows = meshes(axes);
    expect(arrows).toHaveLength(3);
    expect(new Set(arrows.map((m) => m.geometry)).size).toBe(1);
    expect(new Set(arrows.map((m) => m.material)).size).toBe(3); // one colour each
    axes.updateMatrixWorld(true);
    const tips = arrows.map((m) => new Box3().setFromObject(m));
    expect(tips[0]!.max.x).toBeCloseTo(1.6, 6);
    expect(tips[1]!.max.y).toBeCloseTo(1.6, 6);
    expect(tips[2]!.max.z).toBeCloseTo(1.6, 6);
  });

  test('the aircraft keeps its shape: wings and tail plane share one mesh, nose along +Z, fin up', () => {
    const plane = createAircraft();
    const parts = meshes(plane);
    expect(parts).toHaveLength(5);
    expect(new Set(parts.map((m) => m.material)).size).toBe(5);
    plane.updateMatrixWorld(true);
    const box = new Box3().setFromObject(plane);
    expect(box.max.x).toBeCloseTo(1.0, 6); // wing tips at ±1
    expect(box.min.x).toBeCloseTo(-1.0, 6);
    expect(box.max.z).toBeCloseTo(1.245, 3); // the nose cone's tip: 1.02 + 0.45 / 2
    expect(box.max.y).toBeCloseTo(0.46, 6); // the fin's top: 0.25 + 0.42 / 2
    const wings = parts.find((m) => bounds(m.geometry).max.x > 0.9)!;
    expect(bounds(wings.geometry).min.z).toBeCloseTo(-0.79, 6); // the tail plane is in the same geometry
  });
});
