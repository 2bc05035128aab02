/**
 * The `<rotation-demo name="…">` custom element that slides use to place a demo.
 *
 * It stays light (names and the registry only, never three.js): it shows a labelled placeholder of
 * the demo's final size at once (no layout jump), loads and mounts the demo when the element comes
 * near the viewport (src/scene/visibility.ts), and disposes it when it has stayed away for a moment
 * (UNMOUNT_DELAY_MS) or leaves the page,
 * so a deck with many demos holds at most a few WebGL contexts (Chromium keeps 16).
 *
 * Every attribute other than `name` (and `class`, `id`, `style`) becomes `DemoOptions.state`, e.g.
 * `<rotation-demo name="gimbal-lock" seq="ZXZ" b="0">` (see src/demos/README.md for each demo's keys).
 */
import { DEMO_TITLES, demoMeta, isDemoName, type DemoName } from './names';
import { loadDemo } from './registry';
import type { DemoHandle } from './types';
import { VISIBILITY_MARGIN, watchVisibility } from '../scene/visibility';
import { DRAWING_TEXT } from '../scene/drawing-note';
import { h } from '../ui/dom';
import { afterFirstPaint, afterNextPaint, afterPainted, nextTask } from '../ui/next-task';
import './element.css';

/** Attributes that are HTML's own, never demo state. */
const NOT_STATE = new Set(['name', 'class', 'id', 'style', 'hidden', 'lang', 'dir', 'title']);

/** Collects the element's demo state from its attributes. */
export function stateFromAttributes(element: Element): Record<string, string> {
  const state: Record<string, string> = {};
  for (const attr of Array.from(element.attributes)) {
    if (!NOT_STATE.has(attr.name) && !attr.name.startsWith('aria-') && !attr.name.startsWith('data-')) state[attr.name] = attr.value;
  }
  return state;
}

/** Where the exact height of a demo shown before at this width is kept (so the next placeholder matches it). */
function heightKey(name: DemoName, width: number): string {
  return `rotation-demo-height:${name}:${Math.round(width / 20) * 20}`;
}
/** True when some height of this demo is remembered (at any width): only then is the element's width worth reading. */
function anyRememberedHeight(name: DemoName): boolean {
  try {
    const prefix = `rotation-demo-height:${name}:`;
    for (let i = 0; i < sessionStorage.length; i++) if (sessionStorage.key(i)?.startsWith(prefix)) return true;
    return false;
  } catch {
    return false;
  }
}
function rememberedHeight(name: DemoName, width: number): number {
  try {
    return Number(sessionStorage.getItem(heightKey(name, width))) || 0;
  } catch {
    return 0; // storage can be unavailable (privacy settings): fall back to the CSS estimate
  }
}
function rememberHeight(name: DemoName, width: number, height: number): void {
  try {
    sessionStorage.setItem(heightKey(name, width), String(Math.round(height)));
  } catch {
    // not stored: the CSS estimate is used next time
  }
}

/**
 * How long a demo must stay out of view before it is disposed. A passing change of the viewport (a
 * phone's address bar, a window resize, print preview, a screenshot) can report it out of view for a
 * frame; disposing then would throw away what the student set and draw the demo anew.
 */
export const UNMOUNT_DELAY_MS = 1500;

/** The placeholder heights of the demo's meta.ts, as custom properties that element.css picks per width. */
function setPlaceholderHeights(element: HTMLElement, name: DemoName): void {
  const { wide, medium, narrow } = demoMeta(name).placeholder;
  element.style.setProperty('--demo-height-wide', `${wide}rem`);
  element.style.setProperty('--demo-height-medium', `${medium}rem`);
  element.style.setProperty('--demo-height-narrow', `${narrow}rem`);
}

class RotationDemoElement extends HTMLElement {
  #unwatch: (() => void) | null = null;
  #handle: DemoHandle | null = null;
  #host: HTMLElement | null = null;
  #generation = 0;
  #lastHeight = 0;
  #unmountTimer: ReturnType<typeof setTimeout> | undefined;

  connectedCallback(): void {
    const name = this.getAttribute('name') ?? '';
    if (!isDemoName(name)) {
      this.replaceChildren(message(`There is no demo named "${name}". Check the name in this slide's Markdown.`, 'alert'));
      return;
    }
    this.dataset.state = 'placeholder';
    setPlaceholderHeights(this, name);
    this.#showPlaceholder(name);
    this.#unwatch = watchVisibility(this, {
      show: () => {
        this.#cancelUnmount();
        if (!this.#handle && !this.#host) void this.#mount(name);
      },
      hide: () => {
        if ((this.#handle || this.#host) && this.#unmountTimer === undefined) this.#scheduleUnmount(name, 1);
      },
    });
  }

  disconnectedCallback(): void {
    this.#cancelUnmount();
    this.#unwatch?.();
    this.#unwatch = null;
    this.#generation++;
    this.#handle?.dispose();
    this.#handle = null;
    this.#host = null;
    this.replaceChildren();
  }

  /** Whether some of the element is in the viewport now (not only within the margin around it). */
  #isOnScreen(): boolean {
    const r = this.getBoundingClientRect();
    return r.height > 0 && r.bottom > 0 && r.top < window.innerHeight;
  }

  /** Whether the element is now within VISIBILITY_MARGIN of the viewport (the observer's entry may be stale). */
  #isNearViewport(): boolean {
    const r = this.getBoundingClientRect();
    const margin = parseFloat(VISIBILITY_MARGIN);
    return r.height > 0 && r.bottom > -margin && r.top < window.innerHeight + margin;
  }

  /**
   * Disposes the demo after UNMOUNT_DELAY_MS unless it came back into view. If it looks near the
   * viewport then, the observer's report may be stale: wait once more (a clipping scroll box would
   * fool the position check, so the second time the observer is trusted).
   */
  #scheduleUnmount(name: DemoName, recheck: number): void {
    this.#unmountTimer = setTimeout(() => {
      this.#unmountTimer = undefined;
      if (recheck > 0 && this.#isNearViewport()) this.#scheduleUnmount(name, recheck - 1);
      else this.#unmount(name);
    }, UNMOUNT_DELAY_MS);
  }

  #cancelUnmount(): void {
    clearTimeout(this.#unmountTimer);
    this.#unmountTimer = undefined;
  }

  #showPlaceholder(name: DemoName): void {
    // The same words as the figure's note until its first picture (scene/drawing-note.ts), so the
    // swap from this box to the demo shows no change of text.
    const box = h(
      'div',
      { class: 'rotation-demo-placeholder', role: 'status', 'aria-label': `${DEMO_TITLES[name]}: loading the demo` },
      h('p', { class: 'demo-drawing-title', elementtiming: 'demo-placeholder' }, DEMO_TITLES[name]),
      h('p', { class: 'demo-drawing-text' }, DRAWING_TEXT),
    );
    // Keep the height the demo had (here, or earlier at this width), so the text around it never moves.
    // The width is read only when a height is remembered: reading it lays out the page while the
    // slide is being built (about 100 ms on slide 58 on a loaded 2-core machine), and on a first
    // visit the CSS estimate from meta.ts is all there is anyway.
    const height = this.#lastHeight || (anyRememberedHeight(name) ? rememberedHeight(name, this.clientWidth) : 0);
    if (height > 0) box.style.height = `${height}px`;
    this.replaceChildren(box);
  }

  async #mount(name: DemoName): Promise<void> {
    const mine = ++this.#generation;
    const host = document.createElement('div');
    host.className = 'rotation-demo-host';
    this.#host = host;
    try {
      // The slide's text and math first: the demo's code (three.js), and the GPU after it, are asked
      // for once the page has painted, so they share neither the network nor the main thread with
      // that paint (Lighthouse's mobile preset counts requests started before a paint towards it).
      // On the screen, the placeholder's title is painted in the same frame as the slide's text, and
      // Element Timing says when that paint happened (a frame begun is not yet a frame shown: with a
      // software compositor the code was asked for 25 ms before the slide's title was on the screen).
      // Within the margin below the screen, nothing of it is painted: the next frame is enough there.
      await afterFirstPaint();
      const title = this.querySelector('.rotation-demo-placeholder [elementtiming]');
      if (title && this.#isOnScreen()) await afterPainted(title);
      else await afterNextPaint();
      if (mine !== this.#generation) return;
      const mount = await loadDemo(name);
      if (mine !== this.#generation) return;
      // Mount off to the side first, then swap, so the placeholder stays until the demo has content.
      const handle = await mount(host, { embedded: true, state: stateFromAttributes(this) });
      // The swap lays the demo out: in a task of its own, not the one that built it.
      await nextTask();
      if (mine !== this.#generation) {
        handle.dispose();
        return;
      }
      this.#handle = handle;
      this.replaceChildren(host);
      this.dataset.state = 'mounted';
      const height = this.getBoundingClientRect().height;
      if (height > 0) rememberHeight(name, this.clientWidth, height);
    } catch (error) {
      if (mine !== this.#generation) return;
      this.#host = null;
      this.dataset.state = 'error';
      this.replaceChildren(message(`The demo "${DEMO_TITLES[name]}" could not be loaded. Reload the page to try again.`, 'alert'));
      console.warn('demo failed to load', error);
    }
  }

  #unmount(name: DemoName): void {
    this.#generation++;
    const height = this.getBoundingClientRect().height;
    if (this.#handle && height > 0) {
      this.#lastHeight = height;
      rememberHeight(name, this.clientWidth, height);
    }
    this.#handle?.dispose();
    this.#handle = null;
    this.#host = null;
    this.dataset.state = 'placeholder';
    this.#showPlaceholder(name);
  }
}

function message(text: string, role: 'status' | 'alert'): HTMLElement {
  const p = document.createElement('p');
  p.className = 'rotation-demo-message';
  p.setAttribute('role', role);
  p.textContent = text;
  return p;
}

if (!customElements.get('rotation-demo')) customElements.define('rotation-demo', RotationDemoElement);
