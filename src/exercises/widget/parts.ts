/**
 * The answer controls of one part, per answer kind: a textbox with live preview (quaternion, vector,
 * number), radio buttons or checkboxes (choice), a text area with a model answer to compare
 * (explain), and a model to turn onto a ghost (orientation). Each returns a `PartUI` the widget
 * reads when the student presses Check.
 */
import { h, setTrustedHtml } from '../../ui/dom';
import { LIMITS, quat as Qm, type Q } from '../../notation';
import { ORIENTATION_KEYS_HELP } from './orientation-keys';
import { visibleText } from '../../notation/errors';
import type { AnswerPart, ChoicePart, ExplainPart, OrientationPart, Params, StudentAnswer } from '../types';
import { partHelp } from './help';
import { labelledQuaternion, previewModel, startRotation, targetRotation, type PreviewModel } from './preview-model';
import { watchVisibility } from '../../scene/visibility';

/** What the widget needs from each part's controls. */
export interface PartUI {
  readonly part: AnswerPart;
  readonly element: HTMLElement;
  /** The accessible name of the field: `Answer` or `Answer (a)`. */
  readonly name: string;
  /**
   * How messages refer to the part: `part (b)` for a lettered label, else the name. A label is often
   * a whole question ("(b) Why? Explain in one or two sentences…"), too long to quote in a sentence.
   */
  readonly ref: string;
  /** The student's answer as it stands. */
  read(): StudentAnswer;
  /** Marks the field as unreadable (or clears the mark) and moves focus to it. */
  markInvalid(invalid: boolean): void;
  /** For explain parts: reveals the model answer and asks the student to judge (calls `onJudged`). */
  reveal?(onJudged: (ok: boolean) => void): void;
  /** Shows the preview now instead of after the debounce. */
  flush?(): void;
  dispose(): void;
}

/** Services the parts share with the widget. */
export interface PartEnv {
  readonly uid: string;
  readonly params: Params;
  /** Grades the whole exercise (Enter in a textbox). */
  readonly check: () => void;
  /** Lazily loaded modules (KaTeX, the 3D views), shared by all parts of one widget. */
  readonly katex: () => Promise<typeof import('katex')['default']>;
  readonly views: () => Promise<typeof import('./rotation-view')>;
  /** True when the page may create WebGL views (the stage itself copes when WebGL is missing). */
  readonly allow3d: boolean;
  /** Help texts already shown in this widget, with the id of their element: repeated help is shown once. */
  readonly helpShown?: Map<string, string>;
  /**
   * True while a button under the fields (Check, a hint) is pressed: a preview that appeared then (and
   * with it a 3D view) would move the button away from the pointer between press and release, and the
   * click would be lost. The preview waits; `check()` shows it anyway.
   */
  readonly previewsHeld?: () => boolean;
}

const PREVIEW_DELAY_MS = 250;

/**
 * Keeps a WebGL view alive only while its slot is near the screen (DESIGN.md: create a context when
 * it becomes visible, dispose it when it leaves), so a slide with many exercises stays far below
 * Chromium's 16 live contexts. A hidden slot wants no view.
 */
function whileVisible<V extends { readonly element: HTMLElement; dispose(): void }>(
  slot: HTMLElement,
  create: () => Promise<V>,
  onShow: (view: V) => void,
): { refresh(): void; current(): V | null; dispose(): void } {
  let view: V | null = null;
  let loading = false;
  let disposed = false;
  let visible = false;
  const refresh = (): void => {
    if (disposed) return;
    if (visible && !slot.hidden && !view && !loading) {
      loading = true;
      void create().then((v) => {
        loading = false;
        if (disposed || !visible || slot.hidden) return v.dispose();
        view = v;
        slot.append(v.element);
        onShow(v);
      });
    } else if ((!visible || slot.hidden) && view) {
      view.dispose();
      view.element.remove();
      view = null;
    }
  };
  const setVisible = (now: boolean): void => {
    visible = now;
    refresh();
  };
  const unwatch = watchVisibility(slot, { show: () => setVisible(true), hide: () => setVisible(false) });
  return {
    refresh,
    current: () => view,
    dispose() {
      disposed = true;
      unwatch();
      view?.dispose();
      view = null;
    },
  };
}

/** Text of rendered content for an accessible name: KaTeX's hidden HTML copy and TeX annotations left out. */
export function plainText(el: HTMLElement): string {
  const clone = el.cloneNode(true) as HTMLElement;
  clone.querySelectorAll('.katex-html, annotation, [aria-hidden="true"]').forEach((n) => n.remove());
  return (clone.textContent ?? '').replace(/\s+/g, ' ').trim();
}

function replace(el: HTMLElement, ...children: (Node | null)[]): void {
  el.replaceChildren(...children.filter((c): c is Node => c !== null));
}

/** `part (b)` when the label starts with its letter, else the field's `name` (see `PartUI.ref`). */
export function partRef(part: AnswerPart, name: string): string {
  const letter = /^\(([a-z])\)/i.exec(part.label ?? '');
  return letter ? `part (${letter[1]})` : name;
}

function fieldName(part: AnswerPart, count: number, suffix = ''): string {
  const label = part.label ?? (count > 1 ? part.id : '');
  // "Answer (a) …" for lettered parts, "Answer: Orientation of the model" for a plain label.
  const joined = !label ? '' : /^[([]/.test(label) ? ` ${label}` : `: ${label}`;
  return `Answer${joined}${suffix}`;
}

/** The help under a field: the author's own (`help:` in the file), else the kind's one line. */
export function formatHelp(part: AnswerPart, params: Params = {}): string {
  if (part.help) return part.help;
  // Every text kind's help comes from ./help, whose every example form is tested.
  return partHelp(part, params)?.text ?? '';
}

/**
 * The help element: the one line, and the other forms in a closed "more forms" disclosure, so the
 * field is near its question on a phone and every form is still one tap away.
 */
function helpElement(part: AnswerPart, params: Params, id: string): HTMLElement {
  const more = part.help ? undefined : partHelp(part, params)?.more;
  const line = formatHelp(part, params);
  if (!more) return h('p', { class: 'exercise-help', id }, line);
  return h('div', { class: 'exercise-help', id }, h('p', {}, line), h('details', { class: 'exercise-help-more' }, h('summary', {}, 'more forms'), h('p', {}, more)));
}

/** Builds the controls of one part. */
export function createPartUI(part: AnswerPart, count: number, env: PartEnv): PartUI {
  switch (part.kind) {
    case 'quaternion':
    case 'vector':
    case 'number':
    case 'matrix':
    case 'euler':
    case 'axis-angle':
      return textPart(part, count, env);
    case 'choice':
      return choicePart(part, count, env);
    case 'explain':
      return explainPart(part, count, env);
    case 'orientation':
      return orientationPart(part, count, env);
  }
}

function textPart(part: AnswerPart, count: number, env: PartEnv): PartUI {
  const id = `${env.uid}-${part.id}`;
  const name = fieldName(part, count);
  // A matrix is typed one row per line, so it gets a text area (Enter starts a new row, Ctrl+Enter checks).
  const multiline = part.kind === 'matrix';
  const input: HTMLElement & { value: string } = h(multiline ? 'textarea' : 'input', {
    ...(multiline ? { rows: 3 } : { type: 'text' }),
    id,
    class: 'exercise-input',
    autocomplete: 'off',
    autocapitalize: 'off',
    spellcheck: 'false',
    // The answer language reads at most this many characters: the field takes no more.
    maxlength: LIMITS.maxLength,
    'data-part': part.id,
  });
  // The same help under every part of a multi-part exercise says nothing new: show it once, and
  // let later fields point to the first one for screen readers.
  const help = formatHelp(part, env.params) + (part.help ? '' : (partHelp(part, env.params)?.more ?? ''));
  const shownAt = env.helpShown?.get(help);
  if (shownAt === undefined) env.helpShown?.set(help, `${id}-help`);
  input.setAttribute('aria-describedby', `${shownAt ?? `${id}-help`} ${id}-preview`);
  const preview = h('div', { class: 'exercise-preview', id: `${id}-preview`, 'data-state': 'empty' });
  const element = h(
    'div',
    { class: `exercise-part exercise-part--${part.kind}`, 'data-part': part.id },
    h('label', { for: id, class: 'exercise-label' }, name),
    input,
    // Under the field, not before it: the question and the field stay together (issue 31).
    shownAt === undefined ? helpElement(part, env.params, `${id}-help`) : null,
    preview,
  );
  const target = env.allow3d ? targetRotation(part, env.params) : undefined;
  let disposed = false;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let shown = '';
  let renderId = 0;
  let latestRotation: Q | null = null;
  // The 3D comparison appears with the first readable rotation and then stays (no layout jumps).
  const slot = h('div', { class: 'exercise-view-slot', hidden: true });
  if (target) element.append(slot);
  const views = target
    ? whileVisible(
        slot,
        () => env.views().then((m) => m.createCompareView(target)),
        (v) => v.setStudent(latestRotation),
      )
    : null;
  const showRotation = (q: Q | null) => {
    latestRotation = q;
    if (!views || disposed) return;
    if (q && slot.hidden) {
      slot.hidden = false;
      views.refresh();
    }
    views.current()?.setStudent(q);
  };

  const render = (model: PreviewModel) => {
    const mine = ++renderId;
    preview.dataset.state = model.kind;
    if (model.kind === 'empty') {
      preview.replaceChildren();
      showRotation(null);
      return;
    }
    if (model.kind === 'error') {
      // The last readable rotation would be misleading next to an unreadable answer.
      showRotation(null);
      const at = Math.min(Math.max(model.position - 1, 0), model.text.length);
      const shownText = model.text.length > 80 ? null : model.text;
      // The marked character, whole (a surrogate pair is one character to the student).
      const cp = shownText?.codePointAt(at);
      const marked = cp === undefined ? '' : String.fromCodePoint(cp);
      replace(
        preview,
        h('p', { class: 'exercise-preview-error', dir: 'ltr' }, h('strong', {}, 'Cannot read this yet: '), model.message + '.'),
        shownText !== null
          ? h(
              'p',
              { class: 'exercise-preview-source', 'aria-hidden': 'true' },
              // The text as typed, but an invisible or bidirectional control character shows as ⟨U+202E⟩:
              // raw, U+202E would turn the rest of the line around and U+200B would mark nothing.
              h('code', { dir: 'ltr' }, visibleText(shownText.slice(0, at)), h('mark', {}, visibleText(marked) || ' '), visibleText(shownText.slice(at + marked.length))),
            )
          : null,
      );
      return;
    }
    const math = h('span', { class: 'exercise-preview-math' }, model.latex);
    replace(
      preview,
      h('p', { class: 'exercise-preview-line' }, h('span', { class: 'exercise-preview-key' }, 'Reads as '), math),
      h('p', { class: 'exercise-preview-line' }, h('span', { class: 'exercise-preview-key' }, 'Value '), h('span', { class: 'exercise-preview-value' }, model.valueText)),
      model.note ? h('p', { class: 'exercise-preview-note' }, model.note) : null,
    );
    void env.katex().then((katex) => {
      if (mine !== renderId) return;
      try {
        katex.render(model.latex, math, { throwOnError: false, output: 'htmlAndMathml' });
      } catch {
        math.textContent = model.latex;
      }
    });
    showRotation(model.rotation ?? null);
  };

  const update = (now = false) => {
    timer = undefined;
    if (!now && env.previewsHeld?.()) {
      timer = setTimeout(() => update(), PREVIEW_DELAY_MS);
      return;
    }
    if (input.value === shown) return;
    shown = input.value;
    render(previewModel(part, input.value, env.params));
  };

  input.addEventListener('input', () => {
    input.removeAttribute('aria-invalid');
    if (timer) clearTimeout(timer);
    // Too long to read (only a script can put it there, past maxlength): say so now, nothing to wait for.
    if (input.value.length > LIMITS.maxLength) update();
    else timer = setTimeout(() => update(), PREVIEW_DELAY_MS);
  });
  input.addEventListener('keydown', (event) => {
    if (event.key === 'Enter' && (!multiline || event.ctrlKey || event.metaKey)) {
      event.preventDefault();
      env.check();
    }
  });

  return {
    part, element, name, ref: partRef(part, name),
    read: () => ({ kind: 'text', text: input.value }),
    markInvalid(invalid) {
      if (invalid) {
        input.setAttribute('aria-invalid', 'true');
        input.focus();
      } else input.removeAttribute('aria-invalid');
    },
    flush() {
      if (timer) clearTimeout(timer);
      update(true);
    },
    dispose() {
      disposed = true;
      if (timer) clearTimeout(timer);
      views?.dispose();
    },
  };
}

function choicePart(part: ChoicePart, count: number, env: PartEnv): PartUI {
  const name = fieldName(part, count);
  const group = `${env.uid}-${part.id}`;
  const inputs: HTMLInputElement[] = [];
  const options = part.choices.map((choice) => {
    const input = h('input', { type: part.multiple ? 'checkbox' : 'radio', name: group, value: choice.id, id: `${group}-${choice.id}` });
    inputs.push(input);
    const text = h('span', { class: 'exercise-choice-label' });
    setTrustedHtml(text, choice.labelHtml);
    // A label that is only a formula has no text name for assistive tech (KaTeX's MathML is not
    // counted by every engine): name the option by its visible words and the formula's MathML text.
    input.setAttribute('aria-label', plainText(text));
    return h('label', { class: 'exercise-choice', for: `${group}-${choice.id}` }, input, text);
  });
  const element = h(
    'fieldset',
    { class: 'exercise-part exercise-part--choice', 'data-part': part.id },
    h('legend', { class: 'exercise-label' }, name),
    h('p', { class: 'exercise-help' }, part.multiple ? 'Select every right option.' : 'Choose one.'),
    ...options,
  );
  return {
    part, element, name, ref: partRef(part, name),
    read: () => ({ kind: 'choices', selected: inputs.filter((i) => i.checked).map((i) => i.value) }),
    markInvalid(invalid) {
      if (invalid) inputs[0]?.focus();
    },
    dispose() {},
  };
}

function explainPart(part: ExplainPart, count: number, env: PartEnv): PartUI {
  const id = `${env.uid}-${part.id}`;
  const name = fieldName(part, count, count > 1 || part.label ? '' : ' (your explanation)');
  const area = h('textarea', { id, class: 'exercise-textarea', rows: 4, 'aria-describedby': `${id}-help` });
  const model = h('div', { class: 'exercise-model', hidden: true });
  const element = h(
    'div',
    { class: 'exercise-part exercise-part--explain', 'data-part': part.id },
    h('label', { for: id, class: 'exercise-label' }, name),
    h('p', { class: 'exercise-help', id: `${id}-help` }, 'Write it in your own words. This part is not graded by the computer: after Check you compare it with a model answer yourself.'),
    area,
    model,
  );
  return {
    part, element, name, ref: partRef(part, name),
    read: () => ({ kind: 'text', text: area.value }),
    markInvalid(invalid) {
      if (invalid) area.focus();
    },
    reveal(onJudged) {
      const body = h('div', { class: 'exercise-model-body' });
      setTrustedHtml(body, part.modelHtml);
      const said = h('p', { class: 'exercise-model-judged', role: 'status' });
      const yes = h('button', { type: 'button', class: 'exercise-button' }, 'Yes, I had the main point');
      const no = h('button', { type: 'button', class: 'exercise-button exercise-button--secondary' }, 'Not quite');
      yes.addEventListener('click', () => {
        said.textContent = 'Marked as understood.';
        onJudged(true);
      });
      no.addEventListener('click', () => {
        said.textContent = 'Read the model answer again, then rewrite yours.';
        onJudged(false);
      });
      model.replaceChildren(h('h4', {}, 'Model answer'), body, h('p', {}, 'Does your explanation say the same?'), h('div', { class: 'exercise-actions' }, yes, no), said);
      model.hidden = false;
    },
    dispose() {},
  };
}

const STEP_DEG = 5;
const AXES = [
  ['X', { x: 1, y: 0, z: 0 }],
  ['Y', { x: 0, y: 1, z: 0 }],
  ['Z', { x: 0, y: 0, z: 1 }],
] as const;

function orientationPart(part: OrientationPart, count: number, env: PartEnv): PartUI {
  const name = fieldName(part, count, part.label ? '' : ' (the model\u2019s orientation)');
  const start = startRotation(part, env.params);
  const target = targetRotation(part, env.params) ?? Qm.ONE;
  let q: Q = start;
  const readout = h('p', { class: 'exercise-orientation-readout', 'aria-live': 'polite', 'data-testid': 'orientation-readout' });
  const figureSlot = h('div', { class: 'exercise-view-slot exercise-view-slot--orientation', hidden: !env.allow3d });
  const set = (next: Q) => {
    q = Qm.normalize(next) ?? Qm.ONE;
    readout.textContent = `Model rotation: ${labelledQuaternion(q)}`;
    views?.current()?.set(q);
  };
  const turn = (delta: Q) => set(Qm.mul(delta, q));
  const views = env.allow3d
    ? whileVisible(
        figureSlot,
        () => env.views().then((m) => m.createOrientationView(target, turn)),
        (v) => v.set(q),
      )
    : null;
  const buttons = AXES.flatMap(([axisName, axis]) =>
    [-STEP_DEG, STEP_DEG].map((deg) => {
      const b = h(
        'button',
        // The accessible name starts with the visible text (WCAG 2.5.3, label in name).
        { type: 'button', class: 'exercise-button exercise-turn', 'aria-label': `${axisName} ${deg > 0 ? '+' : '−'}${STEP_DEG}°: turn ${deg > 0 ? '+' : '−'}${STEP_DEG}° about the ${axisName} axis` },
        `${axisName} ${deg > 0 ? '+' : '−'}${STEP_DEG}°`,
      );
      b.addEventListener('click', () => turn(Qm.fromAxisAngle(axis, (deg * Math.PI) / 180)));
      return b;
    }),
  );
  const reset = h('button', { type: 'button', class: 'exercise-button exercise-button--secondary' }, 'Back to the start');
  reset.addEventListener('click', () => set(start));
  const controls = h('div', { class: 'exercise-turns-row' }, h('div', { class: 'exercise-turns', role: 'group', 'aria-label': `${name}: turn the model` }, ...buttons), reset);
  const element = h(
    'div',
    { class: 'exercise-part exercise-part--orientation', 'data-part': part.id },
    h('p', { class: 'exercise-label', id: `${env.uid}-${part.id}-label` }, name),
    h(
      'p',
      { class: 'exercise-help' },
      `Turn the solid aircraft until it covers the see-through ghost: drag it; or on the view, ${ORIENTATION_KEYS_HELP}; or the buttons, ±5° about the world X, Y and Z axes. Then press Check.`,
    ),
    figureSlot,
    controls,
    readout,
  );
  set(start);
  return {
    part, element, name, ref: partRef(part, name),
    read: () => ({ kind: 'rotation', q: { x: q.x, y: q.y, z: q.z, w: q.w } }),
    markInvalid(invalid) {
      if (invalid) buttons[0]?.focus();
    },
    dispose() {
      views?.dispose();
    },
  };
}
