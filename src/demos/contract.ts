/**
 * The demo contract: `defineDemo({ meta, state, build })` is what every `view.ts` exports as its
 * module. The contract owns what all demos share, so each demo's `build` only builds its scene:
 *
 * - the layout (figure, panel, description) labelled from `meta`;
 * - the deep link: `state.parse(query)` (pure, in the demo's `state.ts`) gives the initial state and
 *   the problems; the problems are shown as a note in the panel and end the text description;
 * - the 3D stage (`ctx.createStage`), resize (`ctx.onResize`) and play/pause (`ctx.timeline`);
 * - dispose, in one order: timelines stop, resize observers disconnect, the demo's own clean-ups
 *   run (last registered first), the stages free their GPU resources, the layout leaves the page.
 */
import { h } from '../ui/dom';
import { nextTask } from '../ui/next-task';
import { createLayout, type DemoLayout } from '../scene/layout';
import { showDrawingNote } from '../scene/drawing-note';
// Only the types: a 3D demo hands its definition createStage itself (DemoDefinition.createStage), so an
// SVG demo's chunk does not import the stage and three.js with it.
import type { createStage, Stage, StageOptions } from '../scene/stage';
import { createTimeline, type Timeline, type TimelineOptions } from '../scene/timeline';
import { tryThisFor, type DemoMeta } from './meta-types';
import type { DemoHandle, DemoStateModule, MountDemo } from './types';
import { shorten } from '../notation/errors';

export type { DemoStateModule, ParsedState } from './types';

/** What `build` gets from the contract. */
export interface DemoContext<S> {
  /** The initial state, read from the deep link. */
  readonly state: S;
  /** What the deep link asked for and could not be had (already shown in the panel). */
  readonly problems: readonly string[];
  /** True inside a slide (compact), false on `#/demo/<name>`. */
  readonly embedded: boolean;
  readonly layout: DemoLayout;
  /** The element that holds the layout: the wrapper when the layout spec asks for one, else the host. */
  readonly container: HTMLElement;
  /** Sets the figure's text description; the deep link's problems are appended. */
  describe(text: string): void;
  /** A 3D stage on the layout's figure, disposed with the demo (after the demo's own clean-ups). */
  createStage(options: StageOptions): Stage;
  /**
   * Calls `callback` when `element` (default: the figure) changes size, and once after the first layout
   * (ResizeObserver's first report): the place to read a view's size, since the page is laid out then.
   * A build that reads sizes itself lays the page out inside its own task.
   */
  onResize(callback: () => void, element?: Element): void;
  /** A play/pause timeline, stopped first on dispose; its frames come from the demo's stage when it has one. */
  timeline(options: TimelineOptions): Timeline;
  /** Runs `cleanup` on dispose (before the stages are freed). */
  onDispose(cleanup: () => void): void;
  /**
   * Ends the build's current task: what the build does after `await ctx.step()` runs in a task of its
   * own, so that a long build is not one long task (the browser paints and handles input between the
   * two). An async build's demo takes no input until the build has ended (its layout is inert), so no
   * handler runs on a half-built demo.
   */
  step(): Promise<void>;
  /**
   * Shows the Try-this line of `meta.tryThisBy` for `value` (e.g. when gizmos changes mode); a line the
   * slide gave (`try="…"`) stays.
   */
  showTryFor(value: string): void;
}

/** How the contract lays a demo out. */
export interface LayoutSpec {
  /** Captions of the figure's views (one view per caption; default one view without caption). */
  readonly viewCaptions?: readonly string[];
  /** Extra classes on the demo's root (e.g. `demo--wide` for side-by-side views). */
  readonly classes?: readonly string[];
  /** A class for a wrapper element around the layout (for demos whose CSS scopes everything). */
  readonly wrapper?: string;
}

/** A demo definition. */
export interface DemoDefinition<S> {
  readonly meta: DemoMeta;
  readonly state: DemoStateModule<S>;
  readonly layout?: LayoutSpec | ((state: S, embedded: boolean) => LayoutSpec);
  /**
   * `createStage` from `scene/stage`, for a demo whose `build` calls `ctx.createStage`. The demo passes
   * it so that three.js is in the 3D demos' chunks only, not in the contract every demo loads.
   */
  readonly createStage?: typeof createStage;
  /** Builds the scene and panel; may be async, yielding between parts with `ctx.step()`. */
  build(context: DemoContext<S>): void | Promise<void>;
}

/** A demo's module: its metadata and its `mount`. */
export interface DemoModule {
  readonly meta: DemoMeta;
  readonly mount: MountDemo;
}

/**
 * The attribute (or deep-link key) with which a slide gives a demo its own Try-this line, when the
 * slide asks something specific: `<rotation-demo name="rotate-point" compose="1" try="…">`. It is not
 * part of the demo's state.
 */
export const TRY_KEY = 'try';

/** The Try-this line's element: "Try this:" and the line, first in the demo (under the page's or slide's title). */
function tryThisLine(text: string): { element: HTMLElement; set(text: string): void } {
  const words = h('span', { class: 'demo-try-text' }, text);
  const element = h('p', { class: 'demo-try', 'data-testid': 'demo-try' }, h('strong', { class: 'demo-try-label' }, 'Try this: '), words);
  return {
    element,
    set(next) {
      if (words.textContent !== next) words.textContent = next;
    },
  };
}

/** The most problems of one link a note lists, and the longest each may be (the values in it are cut already: `quote`). */
const MAX_PROBLEMS = 8;
const MAX_PROBLEM_LENGTH = 240;

/**
 * The text of the note that lists a deep link's problems. A link is anyone's to write: the note (and
 * the description it ends) stays short however long or many its values are.
 */
export function problemsNote(problems: readonly string[]): string {
  const shown = problems.slice(0, MAX_PROBLEMS).map((p) => shorten(p.replace(/\.$/, ''), MAX_PROBLEM_LENGTH));
  const more = problems.length > MAX_PROBLEMS ? `; and ${problems.length - MAX_PROBLEMS} more` : '';
  return `Ignored in the link: ${shown.join('; ')}${more}.`;
}

/** Defines a demo: `export const { meta, mount } = defineDemo({ meta, state, build })`. */
export function defineDemo<S>(definition: DemoDefinition<S>): DemoModule {
  const mountNow: MountDemo = (host, options) => {
    const { [TRY_KEY]: slideLine, ...query } = options.state;
    const parsed = definition.state.parse(query);
    const spec = typeof definition.layout === 'function' ? definition.layout(parsed.state, options.embedded) : (definition.layout ?? {});
    const wrapper = spec.wrapper ? h('div', { class: spec.wrapper }) : null;
    if (wrapper) host.append(wrapper);
    const layout = createLayout(wrapper ?? host, { label: definition.meta.label, embedded: options.embedded, viewCaptions: spec.viewCaptions });
    layout.root.dataset.demo = definition.meta.name;
    const byKey = definition.meta.tryThisBy?.key;
    const stateValue = byKey === undefined ? undefined : (parsed.state as Record<string, unknown>)[byKey];
    const ownLine = slideLine?.trim() ? slideLine.trim() : undefined;
    const tryLine = tryThisLine(ownLine ?? tryThisFor(definition.meta, typeof stateValue === 'string' ? stateValue : undefined));
    layout.root.prepend(tryLine.element);
    if (spec.classes?.length) layout.root.classList.add(...spec.classes);
    const problemsText = parsed.problems.length ? problemsNote(parsed.problems) : '';
    if (problemsText) layout.panel.append(h('p', { class: 'demo-note demo-link-problems', role: 'note' }, problemsText));
    options.onLayout?.();

    const timelines: Timeline[] = [];
    const observers: ResizeObserver[] = [];
    const cleanups: (() => void)[] = [];
    const stages: Stage[] = [];
    let buildEnded!: () => void;
    const built = new Promise<void>((resolve) => (buildEnded = resolve));
    const context: DemoContext<S> = {
      state: parsed.state,
      problems: parsed.problems,
      embedded: options.embedded,
      layout,
      container: wrapper ?? host,
      describe: (text) => layout.describe(problemsText ? `${text} ${problemsText}` : text),
      createStage(stageOptions) {
        if (!definition.createStage) {
          throw new Error(`Demo "${definition.meta.name}": ctx.createStage needs defineDemo({ createStage }), imported from scene/stage.`);
        }
        const stage = definition.createStage(layout.figure, stageOptions);
        stages.push(stage);
        // A 3D figure shows the demo's title and "drawing…" from its first stage on, until the build has
        // ended and every stage has drawn its first frame.
        if (stages.length === 1) {
          cleanups.push(showDrawingNote(layout.figure, definition.meta.title, built.then(() => Promise.all(stages.map((s) => s.firstFrame)))));
        }
        return stage;
      },
      onResize(callback, element = layout.figure) {
        // Without ResizeObserver the callback runs once, now: demos fit their views there, not in the build.
        if (typeof ResizeObserver !== 'function') return void callback();
        const observer = new ResizeObserver(() => callback());
        observer.observe(element);
        observers.push(observer);
      },
      timeline(timelineOptions) {
        // A 3D demo's frames come from its stage, which renders after each step; an SVG demo's from requestAnimationFrame.
        const stage = stages[0];
        const frames = stage ? (step: Parameters<Stage['animate']>[0]) => stage.animate(step) : undefined;
        const timeline = createTimeline({ ...(frames ? { frames } : {}), ...timelineOptions });
        timelines.push(timeline);
        return timeline;
      },
      onDispose: (cleanup) => void cleanups.push(cleanup),
      showTryFor(value) {
        if (ownLine === undefined) tryLine.set(tryThisFor(definition.meta, value));
      },
      step: nextTask,
    };

    let disposed = false;
    const handle: DemoHandle = {
      dispose() {
        if (disposed) return;
        disposed = true;
        for (const timeline of timelines) timeline.dispose();
        for (const observer of observers) observer.disconnect();
        for (const cleanup of cleanups.reverse()) cleanup();
        for (const stage of stages) stage.dispose();
        if (wrapper) wrapper.remove();
        else layout.remove();
      },
    };
    const building = definition.build(context);
    if (!building) {
      buildEnded();
      return handle;
    }
    // Until an async build has ended its demo takes no input, and its panel, filled in part by part, is
    // not shown: the parts would push the panel's last rows down on the screen (a layout shift).
    layout.root.inert = true;
    layout.root.classList.add('demo--building');
    return building.then(
      () => {
        layout.root.inert = false;
        layout.root.classList.remove('demo--building');
        buildEnded();
        return handle;
      },
      (error: unknown) => {
        // A build that fails half-way leaves nothing behind: its stages, observers and layout go.
        handle.dispose();
        throw error;
      },
    );
  };
  // A 3D demo opens its WebGL context in one task, its renderer in the next and builds its scene in a
  // third, so that none of them is one long task (see prepareStage in scene/stage.ts).
  const prepare = definition.createStage?.prepare;
  const mount: MountDemo = prepare
    ? async (host, options) => {
        await prepare();
        await nextTask();
        return mountNow(host, options);
      }
    : mountNow;
  return { meta: definition.meta, mount };
}
