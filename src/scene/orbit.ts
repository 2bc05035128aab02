/**
 * Orbit: every 3D view can be turned by mouse drag, touch drag and the keyboard (DESIGN.md, "Three.js
 * stage rules"). What turns is the camera, around the point the demo aimed it at, never the model: the
 * scene's labels stay on their points and the lesson's numbers do not change.
 *
 * The camera direction is two angles about the target: the azimuth about world up (+Y, the site's up
 * vector) and the elevation above the horizontal plane, clamped below the poles so that "up" stays up on
 * screen. A drag by (dx, dy) px turns by 180° per view height (as the trackball does): dragging right
 * swings the scene right under the pointer, dragging down raises the camera (the near side moves with the
 * pointer). The arrow keys do the same in 5° steps (15° with Shift); Home goes back to the demo's camera.
 *
 * The stage (`addView`) puts every view on its stage's one orbit unless the view is itself the control
 * (`addView(el, { orbit: false })`, or `attachTrackball`, which takes the view over): views of one
 * stage turn together, so side-by-side views stay comparable (the hypersphere's projection and model,
 * slerp-nlerp's three methods). The rotation math is `src/math`; three.js only draws.
 *
 * Touch: the views have `touch-action: pan-y`, so a vertical swipe over a view still scrolls the page
 * (the views fill most of a phone's screen, in slides and on a demo's page), and a drag that starts
 * sideways turns the view and can then tilt it too.
 */
import type { PerspectiveCamera } from 'three';
import { Quaternion, Vec3, degToRad, radToDeg, wrapAngle, type Vec3Like } from '../math';
import { h } from '../ui/dom';

/** The highest (and, negated, lowest) elevation of the camera: short of the pole, where the azimuth would spin. */
export const MAX_ELEVATION = degToRad(80);
/** An arrow key turns by this much, */
export const KEY_STEP = degToRad(5);
/** and by this much with Shift. */
export const KEY_STEP_SHIFT = degToRad(15);

/** How far a finger moves before the orbit decides between a sideways turn and the page's scroll. */
export const TOUCH_SLOP_PX = 8;

/** A camera direction seen from its target, in radians. */
export interface OrbitAngles {
  /** About world up (+Y), from +Z towards +X (a turn to the left, seen from above, increases it). */
  readonly azimuth: number;
  /** Above the horizontal plane (XZ), in [−MAX_ELEVATION, MAX_ELEVATION] once clamped. */
  readonly elevation: number;
}

const UP = new Vec3(0, 1, 0);
const RIGHT = new Vec3(1, 0, 0);
const FRONT = new Vec3(0, 0, 1);

/** The elevation limited to ±`limit` (the default: MAX_ELEVATION). */
export function clampElevation(elevation: number, limit = MAX_ELEVATION): number {
  return Math.min(limit, Math.max(-limit, elevation));
}

/** The angles of a direction (from the target to the camera); any length but zero. */
export function anglesOf(direction: Vec3Like): OrbitAngles {
  const d = Vec3.from(direction).normalize();
  return { azimuth: Math.atan2(d.x, d.z), elevation: Math.asin(Math.min(1, Math.max(-1, d.y))) };
}

/**
 * The unit direction of `angles`: +Z tilted up by the elevation (about −X), then turned about world up
 * by the azimuth, with src/math quaternions.
 */
export function directionOf(angles: OrbitAngles): Vec3 {
  const turn = Quaternion.fromAxisAngle(UP, angles.azimuth).mul(Quaternion.fromAxisAngle(RIGHT, -angles.elevation));
  return turn.rotate(FRONT);
}

/**
 * The pure state of an orbit: the demo's camera direction (`home`) and the current one. No DOM, no
 * three.js: the view's controller feeds it drags and keys, and the stage aims the cameras from it.
 */
export class OrbitModel {
  #home: OrbitAngles;
  #current: OrbitAngles;

  constructor(home: OrbitAngles = { azimuth: 0, elevation: 0 }) {
    this.#home = { azimuth: wrapAngle(home.azimuth), elevation: clampElevation(home.elevation) };
    this.#current = this.#home;
  }

  /** The demo's direction (what Reset returns to). */
  get home(): OrbitAngles {
    return this.#home;
  }

  /** The direction now. */
  get current(): OrbitAngles {
    return this.#current;
  }

  /** The turn from home to now: (Δazimuth in (−π, π], Δelevation). */
  get turn(): OrbitAngles {
    return { azimuth: wrapAngle(this.#current.azimuth - this.#home.azimuth), elevation: this.#current.elevation - this.#home.elevation };
  }

  /** True once the view has been turned away from home (by more than a hundredth of a degree). */
  get turned(): boolean {
    const t = this.turn;
    return Math.abs(t.azimuth) > 1e-4 || Math.abs(t.elevation) > 1e-4;
  }

  /**
   * A new home (the demo placed its camera again, e.g. after a resize), keeping the turn on top of it
   * (the elevation clamped again).
   */
  setHome(home: OrbitAngles): void {
    const t = this.turn;
    this.#home = { azimuth: wrapAngle(home.azimuth), elevation: clampElevation(home.elevation) };
    this.#current = { azimuth: wrapAngle(this.#home.azimuth + t.azimuth), elevation: clampElevation(this.#home.elevation + t.elevation) };
  }

  /** Turns by a drag of (dx, dy) CSS px (y grows downwards) in a view `heightPx` tall: 180° per height. */
  drag(dx: number, dy: number, heightPx: number): void {
    if (!(heightPx > 0) || !Number.isFinite(dx) || !Number.isFinite(dy)) return;
    this.turnBy(-(Math.PI * dx) / heightPx, (Math.PI * dy) / heightPx);
  }

  /**
   * Turns for an arrow key as a drag that way would (5°, 15° with Shift); Home goes back home. Returns
   * false for any other key (the caller leaves it to the page).
   */
  key(key: string, shift = false): boolean {
    const step = shift ? KEY_STEP_SHIFT : KEY_STEP;
    switch (key) {
      case 'ArrowLeft':
        this.turnBy(step, 0);
        return true;
      case 'ArrowRight':
        this.turnBy(-step, 0);
        return true;
      case 'ArrowUp':
        this.turnBy(0, -step);
        return true;
      case 'ArrowDown':
        this.turnBy(0, step);
        return true;
      case 'Home':
        this.reset();
        return true;
      default:
        return false;
    }
  }

  /** Back to the demo's direction. */
  reset(): void {
    this.#current = this.#home;
  }

  /** Turns by (Δazimuth, Δelevation) radians, the elevation clamped. */
  turnBy(dAzimuth: number, dElevation: number): void {
    this.#current = { azimuth: wrapAngle(this.#current.azimuth + dAzimuth), elevation: clampElevation(this.#current.elevation + dElevation) };
  }

  /**
   * The direction for a view whose own home is `viewHome`, turned as this orbit is (views of one stage
   * may start from different directions and turn together).
   */
  directionFor(viewHome: OrbitAngles): Vec3 {
    const t = this.turn;
    return directionOf({ azimuth: viewHome.azimuth + t.azimuth, elevation: clampElevation(viewHome.elevation + t.elevation) });
  }
}

// --- the controller: pointer, keys, the Reset button, and aiming the cameras ---------------------------

/** Where the demo put a camera (recorded by `placeCamera` in stage.ts): the orbit turns around `target`. */
export interface CameraPose {
  readonly position: Vec3Like;
  readonly target: Vec3Like;
}

/** Key of the pose in `camera.userData`. */
export const POSE_KEY = 'orbitPose';

/** Records where the demo puts `camera` (placeCamera calls it), so the orbit turns from there. */
export function recordPose(camera: PerspectiveCamera, pose: CameraPose): void {
  camera.userData[POSE_KEY] = { position: Vec3.from(pose.position), target: Vec3.from(pose.target) };
}

/** A view the orbit turns: its element (which gets the pointer and key handlers) and its camera. */
export interface OrbitView {
  readonly element: HTMLElement;
  readonly camera: PerspectiveCamera;
}

/** Options of `createOrbit` (the stage's own functions). */
export interface OrbitOptions {
  /** Asks the stage for one frame. */
  readonly requestRender: () => void;
  /** Adds a listener that the stage removes on dispose. */
  readonly listen: (target: EventTarget, type: string, handler: (event: Event) => void, options?: AddEventListenerOptions) => void;
}

/** One orbit shared by the views of a stage. */
export interface Orbit {
  /** The state (for tests and for demos that want to know). */
  readonly model: OrbitModel;
  /** Puts a view on this orbit: it becomes draggable and, if it is the first, focusable with the keys and the Reset button. */
  add(view: OrbitView): void;
  /** Takes a view off (it is a control of its own): its camera stays where the demo put it. */
  remove(element: HTMLElement): void;
  /**
   * Points `view`'s camera as the orbit says, from the pose the demo gave it; the stage calls it before
   * fitting and drawing each frame. False for a view not on this orbit (its camera is left alone).
   */
  aim(view: OrbitView): boolean;
}

/** The orbit each element is on, so that `leaveOrbit` can find it. */
const orbitOf = new WeakMap<HTMLElement, Orbit>();

/**
 * Takes `element`'s view off its orbit because the view is itself the control (dragging it turns the
 * object: the trackball). Nothing happens for an element on no orbit.
 */
export function leaveOrbit(element: HTMLElement): void {
  orbitOf.get(element)?.remove(element);
}

/** What the orbit keeps per view. */
interface Member {
  readonly view: OrbitView;
  /** The pose last used: a new one from the demo (placeCamera) resets `home`. */
  pose: CameraPose | null;
  home: OrbitAngles;
  distance: number;
  detach: (() => void)[];
}

/** The words of the first view's accessible name after its caption. */
function accessibleName(caption: string, views: number): string {
  const together = views > 1 ? `; all ${views} views turn together` : '';
  return `${caption || '3D view'}: drag, or use the arrow keys, to turn the view around the scene (Shift: bigger steps; Home: back to the start)${together}`;
}

/**
 * Creates the orbit of one stage (the stage makes it with its first view). The first view carries the
 * keyboard (it is the one tab stop) and, once turned, the quiet
 * "Reset view" button; every view on the orbit can be dragged.
 */
export function createOrbit(options: OrbitOptions): Orbit {
  const model = new OrbitModel();
  const members: Member[] = [];
  let anchor: { element: HTMLElement; reset: HTMLButtonElement; caption: string } | null = null;

  /** Writes the state on the views (for tests: `data-orbit`, `data-orbit-turn` in degrees) and shows Reset. */
  function sync(): void {
    const t = model.turn;
    const turned = model.turned;
    const turnText = `${radToDeg(t.azimuth).toFixed(1)},${radToDeg(t.elevation).toFixed(1)}`;
    for (const m of members) {
      m.view.element.dataset.orbit = turned ? 'turned' : 'home';
      m.view.element.dataset.orbitTurn = turnText;
    }
    if (anchor) {
      anchor.reset.hidden = !turned;
    }
  }

  /** Drags under way, ended when Reset is pressed (a finger still down must not turn the view away again). */
  const dragEnders = new Set<() => void>();
  function endDrags(): void {
    for (const end of dragEnders) end();
  }

  function changed(): void {
    sync();
    options.requestRender();
  }

  function makeAnchor(member: Member): void {
    const element = member.view.element;
    const caption = element.querySelector('.demo-view-caption')?.textContent?.trim() ?? '';
    const reset = h('button', { type: 'button', class: 'demo-view-chip demo-orbit-reset', hidden: true }, 'Reset view');
    // No hint over the picture (it covered content in a phone's small views): the cursor, the accessible
    // name and the demo's own words say that the view turns.
    element.append(reset);
    element.tabIndex = 0;
    element.setAttribute('role', 'group');
    anchor = { element, reset, caption };
    const press = (): void => {
      if (!model.turned) return;
      endDrags();
      model.reset();
      changed();
      // The button hides: keep the focus on the view it belongs to.
      element.focus({ preventScroll: true });
    };
    // The button's own presses are not drags of the view. A finger's press counts when it is lifted on
    // the button: right after a swipe, Chromium may drop the click of the next tap (the swipe's fling
    // ends with it), and the student's first tap must not be lost.
    let pressing: number | null = null;
    options.listen(reset, 'pointerdown', (event) => {
      event.stopPropagation();
      pressing = (event as PointerEvent).pointerId;
    });
    options.listen(reset, 'pointermove', (event) => event.stopPropagation());
    options.listen(reset, 'pointerup', (event) => {
      event.stopPropagation();
      const e = event as PointerEvent;
      const on = pressing === e.pointerId && e.pointerType === 'touch';
      pressing = null;
      if (on) press();
    });
    options.listen(reset, 'click', press);
    options.listen(element, 'keydown', (event) => {
      const e = event as KeyboardEvent;
      if (e.target !== element || e.altKey || e.ctrlKey || e.metaKey) return;
      if (!model.key(e.key, e.shiftKey)) return;
      e.preventDefault();
      changed();
    });
    member.detach.push(() => {
      reset.remove();
      element.removeAttribute('tabindex');
      element.removeAttribute('role');
      element.removeAttribute('aria-label');
      anchor = null;
    });
  }

  function label(): void {
    if (anchor) anchor.element.setAttribute('aria-label', accessibleName(anchor.caption, members.length));
  }

  function listenDrags(member: Member): void {
    const element = member.view.element;
    // A touch drag turns the view only once it has gone sideways: a swipe that starts up or down is
    // the page's scroll (touch-action: pan-y), and the browser may still send a move or two before it
    // cancels the pointer.
    let drag: { x: number; y: number; id: number; height: number; startX: number; startY: number; decided: boolean } | null = null;
    let active = true;
    element.dataset.orbit = 'home';
    const cancel = (): void => {
      drag = null;
    };
    dragEnders.add(cancel);
    options.listen(element, 'pointerdown', (event) => {
      const e = event as PointerEvent;
      if (!active || (e.pointerType === 'mouse' && e.button !== 0)) return;
      // The height is read once, when the drag starts: read on every move it would force a layout.
      drag = { x: e.clientX, y: e.clientY, id: e.pointerId, height: element.clientHeight, startX: e.clientX, startY: e.clientY, decided: e.pointerType !== 'touch' };
      if (e.pointerType !== 'touch') {
        // A mouse drag would otherwise select the page's text.
        e.preventDefault();
        element.setPointerCapture?.(e.pointerId);
      }
      (anchor?.element ?? element).focus({ preventScroll: true });
    });
    options.listen(element, 'pointermove', (event) => {
      const e = event as PointerEvent;
      if (!drag || e.pointerId !== drag.id) return;
      if (!drag.decided) {
        const sideways = Math.abs(e.clientX - drag.startX);
        const upDown = Math.abs(e.clientY - drag.startY);
        if (Math.max(sideways, upDown) < TOUCH_SLOP_PX) return;
        if (upDown >= sideways) {
          drag = null;
          return;
        }
        drag.decided = true;
      }
      model.drag(e.clientX - drag.x, e.clientY - drag.y, drag.height);
      drag.x = e.clientX;
      drag.y = e.clientY;
      changed();
    });
    const end = (event: Event): void => {
      if (drag && (event as PointerEvent).pointerId === drag.id) drag = null;
    };
    // pointercancel: the browser took a vertical touch swipe for scrolling (touch-action: pan-y).
    for (const type of ['pointerup', 'pointercancel', 'lostpointercapture']) options.listen(element, type, end);
    member.detach.push(() => {
      active = false;
      drag = null;
      dragEnders.delete(cancel);
      delete element.dataset.orbit;
      delete element.dataset.orbitTurn;
    });
  }

  /** The pose the demo gave `camera` (placeCamera), or where it is now, looking at the origin. */
  function poseOf(camera: PerspectiveCamera): CameraPose {
    const recorded = camera.userData[POSE_KEY] as CameraPose | undefined;
    if (recorded) return recorded;
    const p = camera.position;
    const pose = { position: new Vec3(p.x, p.y, p.z), target: Vec3.zero() };
    recordPose(camera, pose);
    return pose;
  }

  const orbit: Orbit = {
    model,
    add(view) {
      const member: Member = { view, pose: null, home: { azimuth: 0, elevation: 0 }, distance: 1, detach: [] };
      members.push(member);
      orbitOf.set(view.element, orbit);
      listenDrags(member);
      if (!anchor) makeAnchor(member);
      label();
      sync();
    },
    remove(element) {
      const i = members.findIndex((m) => m.view.element === element);
      if (i < 0) return;
      const [member] = members.splice(i, 1);
      for (const undo of member!.detach) undo();
      orbitOf.delete(element);
      // Back where the demo put it.
      const pose = member!.pose ?? (member!.view.camera.userData[POSE_KEY] as CameraPose | undefined);
      if (pose) {
        member!.view.camera.position.set(pose.position.x, pose.position.y, pose.position.z);
        member!.view.camera.lookAt(pose.target.x, pose.target.y, pose.target.z);
      }
      // The next view carries the keys and the button.
      const next = members[0];
      if (!anchor && next) makeAnchor(next);
      label();
      sync();
    },
    aim(view) {
      const member = members.find((m) => m.view === view);
      if (!member) return false;
      const pose = poseOf(view.camera);
      if (pose !== member.pose) {
        const offset = Vec3.from(pose.position).sub(pose.target);
        member.pose = pose;
        member.distance = offset.length();
        member.home = member.distance > 0 ? anglesOf(offset) : { azimuth: 0, elevation: 0 };
        // The first view's direction is the orbit's home: its elevation is what the clamp is measured from.
        if (member === members[0]) model.setHome(member.home);
      }
      if (!(member.distance > 0)) return false;
      const target = pose.target;
      const eye = Vec3.from(target).add(model.directionFor(member.home).scale(member.distance));
      view.camera.position.set(eye.x, eye.y, eye.z);
      view.camera.up.set(0, 1, 0);
      view.camera.lookAt(target.x, target.y, target.z);
      return true;
    },
  };
  return orbit;
}
