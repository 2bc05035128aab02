/**
 * Framing a view's content clear of the words drawn over it (its caption at the top left, a badge that
 * is always there). A fitted view fills its smaller side with a ball of content, whose top touches the
 * top edge: in a phone's narrow view a caption then covers the labels there (gimbal-lock's "b", the
 * belt's "â"). `clearOfChips` finds how much smaller and how far down (or up) the ball must be drawn
 * to stay clear: the stage moves the camera back by 1/scale and shifts the picture by `shift` px.
 * Pure: rectangles in, numbers out.
 */
import type { Rect } from './labels';

/** How the content's disc is drawn: `scale` (≤ 1) of its fitted size, moved down by `shift` CSS px. */
export interface DiscFit {
  readonly scale: number;
  readonly shift: number;
}

/** The distance from a point to a rectangle (0 inside it). */
function distanceToRect(x: number, y: number, r: Rect): number {
  const dx = Math.max(r.x - x, 0, x - (r.x + r.w));
  const dy = Math.max(r.y - y, 0, y - (r.y + r.h));
  return Math.hypot(dx, dy);
}

/**
 * The largest disc, centred across the view and at most `maxShift` (a share of the height) off its
 * middle, that stays inside a `width`×`height` view and `gap` px clear of every chip; as a scale of the
 * disc that fills the smaller side, and the shift of its centre. Scale 1 and shift 0 when nothing is
 * in the way (then the picture is left exactly as fitted).
 */
export function clearOfChips(width: number, height: number, chips: readonly Rect[], gap = 2, maxShift = 0.15): DiscFit {
  const full = Math.min(width, height) / 2;
  if (!(full > 0) || chips.length === 0) return { scale: 1, shift: 0 };
  const radiusAt = (shift: number): number => {
    const cx = width / 2;
    const cy = height / 2 + shift;
    let r = Math.min(full, cy, height - cy);
    for (const chip of chips) r = Math.min(r, distanceToRect(cx, cy, chip) - gap);
    return r;
  };
  if (radiusAt(0) >= full - 0.5) return { scale: 1, shift: 0 };
  const steps = 24;
  let best = { radius: radiusAt(0), shift: 0 };
  for (let i = -steps; i <= steps; i++) {
    const shift = (i / steps) * maxShift * height;
    const radius = radiusAt(shift);
    if (radius > best.radius + 0.25 || (Math.abs(radius - best.radius) <= 0.25 && Math.abs(shift) < Math.abs(best.shift))) best = { radius, shift };
  }
  return { scale: Math.max(0.5, Math.min(1, best.radius / full)), shift: best.shift };
}
