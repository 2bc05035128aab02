/**
 * Label placement in the 3D views. Labels are sprites (createLabel in model.ts) anchored at a 3D
 * point; before each frame the stage projects them to the screen and runs a simple collision pass:
 * a label that would cover an earlier label, a panel caption, or leave its view is moved a little in
 * screen space (through the sprite's anchor, `Sprite.center`), never in 3D. The placed rectangles are
 * written on the view element (`data-label-rects`) so tests can check that no two labels overlap.
 * A label is never drawn with letters smaller than MIN_LABEL_PX: one far from the camera, or in a
 * phone's small view, is scaled up on screen (its sprite, not its point).
 */
import { Vector3, type PerspectiveCamera, type Scene, type Sprite } from 'three';

/** What createLabel stores in `sprite.userData.label`: the text and the glyphs' share of the sprite. */
export interface LabelInfo {
  readonly text: string;
  /** Width and height of the drawn text as fractions of the sprite (the texture has a margin). */
  readonly widthFraction: number;
  readonly heightFraction: number;
  /** The font size as a fraction of the sprite's height (88 px letters on a 128 px canvas in createLabel). */
  readonly fontFraction?: number;
  /**
   * Where the label's point is across its text: 0.5 (the default) in the middle, 0 at the text's start
   * (the text runs to the right of the point, so growing it for a small screen never covers what is on
   * the point's left, such as the line it names).
   */
  readonly anchorX?: number;
}

/** The smallest letters a 3D label is drawn with, in CSS px: the site's smallest text (--text-xs, 13 px). */
export const MIN_LABEL_PX = 13;

/**
 * What else is drawn over a view and must stay readable: its caption, badges, the gap words of
 * slerp-nlerp and the orbit's hint and Reset button (`demo-view-chip`). Labels are placed clear of them.
 */
export const VIEW_CHIPS = '.demo-view-caption, .demo-badge, .demo-gap-badge, .demo-view-chip';

/** A rectangle in CSS px, relative to the view's top-left corner. */
export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** A placed label: its text and where its glyphs are drawn. */
export interface PlacedLabel extends Rect {
  readonly text: string;
  /** Its font size on screen, CSS px. */
  readonly font: number;
  /** How far the collision pass moved it from its point, CSS px (0: on its point). */
  readonly moved: number;
}

/** True if two rectangles overlap by more than `slack` px in both directions. */
export function overlaps(a: Rect, b: Rect, slack = 0.5): boolean {
  return a.x + a.w - slack > b.x && b.x + b.w - slack > a.x && a.y + a.h - slack > b.y && b.y + b.h - slack > a.y;
}

/** Candidate moves, in units of the label's own size: stay, then small steps in each direction. */
const MOVES: readonly (readonly [number, number])[] = [
  [0, 0], [0, -1], [0, 1], [1, 0], [-1, 0], [1, -1], [-1, -1], [1, 1], [-1, 1], [0, -2], [0, 2], [2, 0], [-2, 0],
];

/**
 * Places rectangles one after the other (earlier ones win): each takes the first candidate move that
 * overlaps nothing placed before and no obstacle, after being pushed inside `bounds`. Returns the
 * offsets (px) chosen for each input; a rectangle with no free spot keeps its first, in-bounds spot.
 */
export function placeRects(rects: readonly Rect[], obstacles: readonly Rect[], bounds: { w: number; h: number }): { dx: number; dy: number }[] {
  const placed: Rect[] = [];
  return rects.map((r) => {
    const inside = (x: number, y: number) => ({
      x: Math.min(Math.max(x, 0), Math.max(0, bounds.w - r.w)),
      y: Math.min(Math.max(y, 0), Math.max(0, bounds.h - r.h)),
    });
    let best = inside(r.x, r.y);
    const spots = MOVES.map(([mx, my]) => inside(r.x + mx * r.w * 0.6, r.y + my * r.h * 0.9));
    // Then just beside each thing in the way (a caption is wide: small steps may not clear it).
    for (const o of [...obstacles, ...placed]) {
      spots.push(inside(r.x, o.y + o.h + 1), inside(r.x, o.y - r.h - 1), inside(o.x + o.w + 1, r.y), inside(o.x - r.w - 1, r.y));
    }
    for (const spot of spots) {
      const box = { ...spot, w: r.w, h: r.h };
      if (!placed.some((p) => overlaps(p, box)) && !obstacles.some((o) => overlaps(o, box))) {
        best = spot;
        break;
      }
    }
    placed.push({ ...best, w: r.w, h: r.h });
    return { dx: best.x - r.x, dy: best.y - r.y };
  });
}

const scratch = new Vector3();
const camSpace = new Vector3();

/** The labels of a scene that are drawn now (visible up to the root, not faded out). */
function visibleLabels(scene: Scene): Sprite[] {
  const found: Sprite[] = [];
  scene.traverseVisible((object) => {
    const sprite = object as Sprite;
    if (sprite.isSprite && sprite.userData.label && ((sprite.material.opacity ?? 1) > 0.05)) found.push(sprite);
  });
  return found;
}

/**
 * Runs the collision pass for one view of `width`×`height` CSS px, avoiding the view's captions, and
 * records the result on `element.dataset.labelRects`.
 */
export function placeLabels(scene: Scene, camera: PerspectiveCamera, element: HTMLElement, width: number, height: number): void {
  const labels = visibleLabels(scene);
  if (labels.length === 0) {
    if (element.dataset.labelRects) delete element.dataset.labelRects;
    return;
  }
  scene.updateMatrixWorld();
  camera.updateMatrixWorld();
  const tanHalf = Math.tan((camera.fov * Math.PI) / 360);
  const rects: (Rect & { sprite: Sprite; spriteW: number; spriteH: number; anchorX: number; font: number })[] = [];
  for (const sprite of labels) {
    sprite.getWorldPosition(scratch);
    camSpace.copy(scratch).applyMatrix4(camera.matrixWorldInverse);
    const depth = -camSpace.z;
    if (depth <= camera.near) continue;
    scratch.project(camera);
    const info = sprite.userData.label as LabelInfo;
    const pxPerUnit = height / (2 * depth * tanHalf);
    // The sprite's own size (from createLabel), grown on screen when its letters would be too small.
    const base = ((sprite.userData.baseScale as [number, number] | undefined) ??= [sprite.scale.x, sprite.scale.y]);
    const font = base[1] * pxPerUnit * (info.fontFraction ?? 88 / 128);
    const grow = font > 0 && font < MIN_LABEL_PX ? MIN_LABEL_PX / font : 1;
    sprite.scale.set(base[0] * grow, base[1] * grow, 1);
    const spriteW = sprite.scale.x * pxPerUnit;
    const spriteH = sprite.scale.y * pxPerUnit;
    const w = spriteW * info.widthFraction;
    const h = spriteH * info.heightFraction;
    const cx = ((scratch.x + 1) / 2) * width;
    const cy = ((1 - scratch.y) / 2) * height;
    // The glyphs' box: centred on the point, or starting at it (anchorX 0; the sprite's margin is half its spare width).
    const anchorX = info.anchorX ?? 0.5;
    const left = anchorX === 0.5 ? cx - w / 2 : cx - anchorX * w;
    rects.push({ sprite, spriteW, spriteH, anchorX, font: font * grow, x: left, y: cy - h / 2, w, h });
  }
  const viewBox = element.getBoundingClientRect();
  const captions = [...element.querySelectorAll<HTMLElement>(VIEW_CHIPS)]
    .filter((c) => c.checkVisibility?.() ?? true)
    .map((c) => {
      const r = c.getBoundingClientRect();
      return { x: r.left - viewBox.left, y: r.top - viewBox.top, w: r.width, h: r.height };
    });
  const moves = placeRects(rects, captions, { w: width, h: height });
  const placed: PlacedLabel[] = rects.map((r, i) => {
    const { dx, dy } = moves[i]!;
    // Moving the anchor by a fraction of the sprite moves the drawing the other way on screen.
    // (For anchorX a: the sprite's centre sits where the glyphs' share a of their width is, on the point.)
    const ax = 0.5 + (r.anchorX - 0.5) * (r.w / r.spriteW);
    r.sprite.center.set(ax - dx / r.spriteW, 0.5 + dy / r.spriteH);
    return {
      text: (r.sprite.userData.label as LabelInfo).text,
      x: round(r.x + dx),
      y: round(r.y + dy),
      w: round(r.w),
      h: round(r.h),
      font: round(r.font),
      moved: round(Math.hypot(dx, dy)),
    };
  });
  element.dataset.labelRects = JSON.stringify(placed);
}

const round = (v: number) => Math.round(v * 10) / 10;
