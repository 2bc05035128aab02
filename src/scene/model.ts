/**
 * Scene pieces shared by the 3D demos, built from three.js primitives (no assets to download):
 * an aircraft with an obvious nose and top, axis arrows with X/Y/Z letters in red/green/blue,
 * and a light rig. The caller adds them to a scene; `disposeObject` (stage.ts) frees them.
 */
import { AXIS_COLOR } from '../ui/palette';
import type { LabelInfo } from './labels';
import {
  AmbientLight,
  BoxGeometry,
  type BufferGeometry,
  CanvasTexture,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  Group,
  Mesh,
  MeshStandardMaterial,
  SphereGeometry,
  Sprite,
  SpriteMaterial,
  SRGBColorSpace,
  type Object3D,
} from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import { Quaternion, Vec3, type Vec3Like } from '../math';

/** Axis colours (X red, Y green, Z blue, the convention of three.js helpers and most editors), as in the page's --x/--y/--z. */
export const AXIS_COLORS = { x: AXIS_COLOR.x.hex, y: AXIS_COLOR.y.hex, z: AXIS_COLOR.z.hex } as const;

/**
 * An aircraft whose nose points along +Z and whose top (the tail fin) points along +Y, wings along X
 * (glTF's convention: the front of an asset faces +Z). Length about 2 units, centred on the origin.
 * The nose cone is orange and the fin is yellow, so its orientation reads at a glance.
 */
export function createAircraft(): Group {
  const plane = new Group();
  plane.name = 'aircraft';
  const body = new MeshStandardMaterial({ color: 0xe8ebf0, roughness: 0.55, metalness: 0.1 });
  const nose = new MeshStandardMaterial({ color: 0xf97316, roughness: 0.5 });
  const fin = new MeshStandardMaterial({ color: 0xfacc15, roughness: 0.5 });
  const wing = new MeshStandardMaterial({ color: 0x64748b, roughness: 0.6 });
  const canopy = new MeshStandardMaterial({ color: 0x1e3a8a, roughness: 0.2, metalness: 0.3 });

  const fuselage = new Mesh(new CylinderGeometry(0.16, 0.11, 1.6, 20), body);
  fuselage.rotation.x = Math.PI / 2; // the cylinder's axis is Y; lay it along Z (drawing only)
  const noseCone = new Mesh(new ConeGeometry(0.16, 0.45, 20), nose);
  noseCone.rotation.x = Math.PI / 2;
  noseCone.position.z = 1.02;
  // Wings and tail plane: one mesh (one draw call) of the same material.
  const wings = new Mesh(mergeInto([new BoxGeometry(2.0, 0.05, 0.42).translate(0, -0.02, 0.1), new BoxGeometry(0.8, 0.04, 0.22).translate(0, 0, -0.68)]), wing);
  const tailFin = new Mesh(new BoxGeometry(0.05, 0.42, 0.28), fin);
  tailFin.position.set(0, 0.25, -0.66);
  const cockpit = new Mesh(new SphereGeometry(0.12, 16, 12), canopy);
  cockpit.scale.set(1, 0.8, 1.8);
  cockpit.position.set(0, 0.12, 0.45);
  plane.add(fuselage, noseCone, wings, tailFin, cockpit);
  return plane;
}

/**
 * A text label that always faces the camera (a sprite with a canvas texture). `size` is the letter
 * height in world units; the sprite is as wide as the text needs. `anchorX` 0 starts the text at the
 * label's position instead of centring it there (labels.ts).
 */
export function createLabel(text: string, color: string, size = 0.32, options: { anchorX?: number } = {}): Sprite {
  const canvas = document.createElement('canvas');
  // A canvas on the CPU: the label is drawn once and uploaded once, and a GPU canvas would cost a
  // context in the GPU process for each label (12 label canvases: 22–44 ms this way, 96–459 ms
  // without, measured in headless Chromium with SwiftShader).
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  const font = 'bold 88px system-ui, sans-serif';
  let width = 128;
  let textWidth = 88 * 0.6 * text.length;
  if (ctx) {
    ctx.font = font;
    textWidth = ctx.measureText(text).width;
    width = Math.max(128, Math.ceil(textWidth + 32));
  }
  canvas.width = width;
  canvas.height = 128;
  if (ctx) {
    ctx.font = font; // resizing the canvas reset the context
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.lineWidth = 12;
    ctx.lineJoin = 'round';
    ctx.strokeStyle = 'rgba(255,255,255,0.92)';
    ctx.strokeText(text, width / 2, 68);
    ctx.fillStyle = color;
    ctx.fillText(text, width / 2, 68);
  }
  const texture = new CanvasTexture(canvas);
  texture.colorSpace = SRGBColorSpace;
  const sprite = new Sprite(new SpriteMaterial({ map: texture, depthTest: false, transparent: true }));
  sprite.scale.set((size * width) / 128, size, 1);
  sprite.renderOrder = 10;
  // For the stage's collision pass (labels.ts): the glyphs' box inside the sprite, outline included.
  const label: LabelInfo = { text, widthFraction: Math.min(1, (textWidth + 12) / width), heightFraction: 0.68, anchorX: options.anchorX ?? 0.5 };
  sprite.userData.label = label;
  return sprite;
}

/**
 * An arrow whose length and direction change (a vector drawn from a point): call `set(from, vector)`
 * with `src/math` vectors; the orientation comes from `Quaternion.fromUnitVectors`, never three.js.
 */
export function createVectorArrow(color: number, radius = 0.022): { group: Group; set(from: Vec3Like, vector: Vec3Like): void } {
  const group = new Group();
  const material = new MeshStandardMaterial({ color, roughness: 0.5 });
  const shaft = new Mesh(new CylinderGeometry(radius, radius, 1, 10), material);
  const head = new Mesh(new ConeGeometry(radius * 3, 1, 14), material);
  group.add(shaft, head);
  return {
    group,
    set(from, vector) {
      const v = Vec3.from(vector);
      const length = v.length();
      group.visible = length > 1e-9;
      if (!group.visible) return;
      const headLength = Math.min(0.2, length * 0.35);
      shaft.scale.set(1, length - headLength, 1);
      shaft.position.y = (length - headLength) / 2;
      head.scale.set(1, headLength, 1);
      head.position.y = length - headLength / 2;
      group.position.set(from.x, from.y, from.z);
      const q = Quaternion.fromUnitVectors({ x: 0, y: 1, z: 0 }, v.normalize());
      group.quaternion.set(q.x, q.y, q.z, q.w);
    },
  };
}

/**
 * An arrow from the origin along +Y of `length`, in `color` (rotate or place the returned group).
 * Shaft and head are one geometry, so one draw call: the playground alone draws six of these per
 * frame, and each mesh costs three.js its own program set-up and uniform uploads.
 */
export function createArrow(length: number, color: number, radius = 0.025): Group {
  return arrowOn(arrowGeometry(length, radius), color);
}

/** An arrow mesh on `geometry` (from arrowGeometry), in a group to rotate or place. */
function arrowOn(geometry: BufferGeometry, color: number): Group {
  const group = new Group();
  group.add(new Mesh(geometry, new MeshStandardMaterial({ color, roughness: 0.5 })));
  return group;
}

/** The geometry of createArrow: shaft and head merged, along +Y from the origin. */
function arrowGeometry(length: number, radius: number): BufferGeometry {
  const headLength = Math.min(0.25, length * 0.3);
  const shaft = new CylinderGeometry(radius, radius, length - headLength, 10).translate(0, (length - headLength) / 2, 0);
  const head = new ConeGeometry(radius * 3, headLength, 14).translate(0, length - headLength / 2, 0);
  return mergeInto([shaft, head]);
}

/** One geometry of `parts` (indexed three.js primitives, already placed), which are freed. */
function mergeInto(parts: BufferGeometry[]): BufferGeometry {
  const merged = mergeGeometries(parts);
  for (const part of parts) part.dispose();
  // Only if the parts' attributes differ: every caller passes primitives with position, normal and uv.
  if (!merged) throw new Error('model.ts: scene parts with different attributes cannot be merged');
  return merged;
}

const CSS_COLORS = { x: AXIS_COLOR.x.css, y: AXIS_COLOR.y.css, z: AXIS_COLOR.z.css } as const;

/**
 * World axes: red X, green Y, blue Z arrows of `length`, each with its letter at the tip, so the
 * colours are never the only cue.
 */
export function createAxes(length = 1.6, options: { letters?: boolean; prefix?: string } = {}): Group {
  const axes = new Group();
  axes.name = 'axes';
  // The three arrows share one geometry (disposing it again is harmless: three.js frees it once).
  const geometry = arrowGeometry(length, 0.025);
  const x = arrowOn(geometry, AXIS_COLORS.x);
  x.rotation.z = -Math.PI / 2; // +Y arrow laid along +X (drawing only)
  const y = arrowOn(geometry, AXIS_COLORS.y);
  const z = arrowOn(geometry, AXIS_COLORS.z);
  z.rotation.x = Math.PI / 2;
  axes.add(x, y, z);
  if (options.letters !== false) {
    const p = options.prefix ?? '';
    const lx = createLabel(`${p}X`, CSS_COLORS.x);
    lx.position.set(length + 0.2, 0, 0);
    const ly = createLabel(`${p}Y`, CSS_COLORS.y);
    ly.position.set(0, length + 0.2, 0);
    const lz = createLabel(`${p}Z`, CSS_COLORS.z);
    lz.position.set(0, 0, length + 0.2);
    axes.add(lx, ly, lz);
  }
  return axes;
}

/** A soft light rig (ambient + two directional lights) that shows the model's shape from any side. */
export function createLights(): Object3D[] {
  const key = new DirectionalLight(0xffffff, 2.2);
  key.position.set(3, 5, 4);
  const fill = new DirectionalLight(0xffffff, 0.8);
  fill.position.set(-4, -2, -3);
  return [new AmbientLight(0xffffff, 0.9), key, fill];
}
