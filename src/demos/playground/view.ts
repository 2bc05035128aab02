/**
 * The representations playground (slides 62–63, 66–68, 72–74): one rotation, shown and
 * editable as every representation at once — quaternion (algebraic and labelled components),
 * axis + angle, rotation vector, Euler angles in any of the 24 sequences, the 3×3 matrix, the pilot's
 * yaw/pitch/roll — with the 3D model, the recap table measured, and what each engine would store,
 * print and write, with copy buttons and a "paste from engine" reader.
 *
 * Editing a field reads it (playground/fields.ts); if it is valid the one rotation changes and every
 * other field, the model, the recap and the engine panel follow; if not, that field says why
 * (`aria-invalid` + a message) and nothing else changes. State keys (deep link or element attributes):
 * `q=x,y,z,w`, `seq` (Euler sequence), `digits`. On its own page the URL follows the state with
 * `history.replaceState` (no history entry per keystroke); inside a slide the URL is left alone.
 */
import { DEG_PER_RAD, EULER_SEQUENCES, Quaternion, isProperEuler, type EulerSequence } from '../../math';
import { h, setText } from '../../ui/dom';
import {
  ENGINE_IDS,
  ENGINES,
  engineView,
  readEngineText,
  type EngineId,
} from './engines';
import {
  EULER_FIELD,
  NUMERIC_FIELDS,
  describeSequence,
  formatAlgebraic,
  formatNumber,
  gimbalFamily,
  readAlgebraic,
  readField,
  type FieldId,
  type FieldResult,
} from './fields';
import { formatCounts, recapRows } from './recap';
import { DIGIT_CHOICES, playgroundState, stateHash, type PlaygroundState } from './state';
import { createPlaygroundView, type PlaygroundView } from './view3d';
import { createGuide } from './guide';
import './style.css';
import { defineDemo } from '../contract';
import { createStage } from '../../scene/stage';
import { meta } from './meta';

let nextId = 0;

/** A field on the page: its boxes, what they show, and its message line. */
interface FieldUi {
  readonly id: FieldId;
  readonly root: HTMLElement;
  readonly inputs: HTMLInputElement[];
  readonly message: HTMLElement;
  /** Full-precision values behind the rounded text of each box (a box the user did not edit keeps it). */
  exact: (number | undefined)[];
  shown: string[];
  /** Reads the boxes. */
  read(): FieldResult;
  /** Shows the rotation q. */
  render(q: Quaternion): void;
}

const PRESETS: readonly { label: string; q: () => Quaternion; title: string }[] = [
  { label: 'Identity', q: () => Quaternion.identity(), title: 'No rotation: 1 (or −1)' },
  { label: '90° left', q: () => Quaternion.fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI / 2), title: 'A turn of 90° to the left: +90° about +Y (slide 59)' },
  { label: '45° left', q: () => Quaternion.fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI / 4), title: 'Half of the 90° left turn (slide 59)' },
  { label: 'Turnabout', q: () => Quaternion.fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI), title: '180° about the up vector: ±j (slide 59)' },
  { label: '90° pitch up', q: () => Quaternion.fromAxisAngle({ x: 1, y: 0, z: 0 }, Math.PI / 2), title: 'Nose up 90°: +90° about +X' },
];

/** The playground: every representation of one rotation, editable. */
export const { mount } = defineDemo({
  meta, state: playgroundState,
  createStage,
  layout: (_state, embedded) => ({ wrapper: `playground ${embedded ? 'playground--embedded' : ''}` }),
  async build(ctx) {
    let state: PlaygroundState = ctx.state;
    const embedded = ctx.embedded;
    const root = ctx.container;
    /** True once the user changed something: only then does the address follow the state. */
    let changed = false;

    // ------------------------------------------------------------ layout: 3D view + panel
    const layout = ctx.layout;
    ctx.describe(
      'The aircraft turned by the current rotation. Its red, green and blue arrows X, Y, Z are its local axes: the three columns of the rotation matrix. ' +
        'The faint arrows are the fixed world axes. Right-handed, +Y up; the nose points along the local −Z, the right wing along +X.',
    );
    let view: PlaygroundView | null = null;
    view = createPlaygroundView((options) => ctx.createStage(options), layout.views[0]!, (delta) => {
      setRotation(delta.mul(state.q).normalize(), null, 'Turned by dragging the model.', { dragging: true });
    });
    // The 3D view in one task, the panel's fields in the next: together they were one task of 35–50 ms.
    await ctx.step();

    const presetButtons = PRESETS.map((p) =>
      h('button', { type: 'button', class: 'demo-button', title: p.title, 'data-preset': p.label }, p.label),
    );
    presetButtons.forEach((b, i) => b.addEventListener('click', () => setRotation(PRESETS[i]!.q(), null, `${PRESETS[i]!.title}.`)));
    const randomButton = h('button', { type: 'button', class: 'demo-button' }, 'Random');
    randomButton.addEventListener('click', () => setRotation(Quaternion.random(), null, 'A random rotation (uniform).'));
    const negateButton = h('button', { type: 'button', class: 'demo-button', title: 'q and −q are the same rotation (slides 56–57)' }, '−q (same rotation)');
    negateButton.addEventListener('click', () => setRotation(state.q.neg(), null, 'Flipped every sign: −q is the same rotation, so only the quaternion numbers changed.'));
    const inverseButton = h('button', { type: 'button', class: 'demo-button', title: 'The inverse rotation: the conjugate q̄' }, 'Invert (q̄)');
    inverseButton.addEventListener('click', () => setRotation(state.q.conjugate(), null, 'Inverted: the conjugate q̄ turns back.'));

    const digitsId = `pg-digits-${++nextId}`;
    const digitsSelect = h('select', { id: digitsId }, ...DIGIT_CHOICES.map((d) => h('option', { value: d, selected: d === state.digits }, String(d))));
    digitsSelect.addEventListener('change', () => {
      state = { ...state, digits: Number(digitsSelect.value) };
      changed = true;
      renderAll(null);
    });

    const status = h('p', { class: 'pg-status', role: 'status' });
    const shareLink = h('a', { class: 'pg-share-link', href: stateHash(state) }, embedded ? 'Open this rotation in the full playground' : 'Link to this rotation');
    const copyLink = h('button', { type: 'button', class: 'demo-button' }, 'Copy link');
    const shareStatus = h('span', { class: 'pg-copy-status', role: 'status' });
    copyLink.addEventListener('click', () => {
      const url = new URL(stateHash(state), location.href).href;
      void copyText(url, shareStatus, 'Link copied.');
    });

    layout.controls.append(
      h('div', { class: 'pg-presets', role: 'group', 'aria-label': 'Example rotations' }, ...presetButtons, randomButton),
      h('div', { class: 'pg-presets', role: 'group', 'aria-label': 'Same or inverse rotation' }, negateButton, inverseButton),
      h('div', { class: 'demo-select' }, h('label', { for: digitsId }, 'Decimals shown'), digitsSelect),
      h('p', { class: 'pg-share' }, shareLink, ' ', copyLink, ' ', shareStatus),
    );
    // The guided example opens the panel on the playground's own page until the student hides it
    // (guide.ts). Not inside a slide: there the slide is the guide, and the demo keeps the height its
    // placeholder holds whether or not the guide was hidden.
    const guide = createGuide({
      show: !embedded,
      focusAxisAngle: () => {
        // The field's card comes into view below the sticky 3D view (its scroll-margin, style.css), which stays.
        const field = fieldById('axisAngle');
        field.root.scrollIntoView({ block: 'nearest' });
        const box = field.inputs[3];
        box?.focus({ preventScroll: true });
        box?.select();
      },
      showEngines: () => {
        if (enginesSection instanceof HTMLDetailsElement) enginesSection.open = true;
        const heading = enginesSection.querySelector<HTMLElement>(`#${enginesHeadingId}`)?.closest<HTMLElement>('h2, summary');
        heading?.setAttribute('tabindex', heading.tagName === 'SUMMARY' ? '0' : '-1');
        engineCards.scrollIntoView({ block: 'start' });
        heading?.focus({ preventScroll: true });
      },
    });
    layout.panel.prepend(guide.element);
    layout.readouts.append(
      h(
        'p',
        { class: 'pg-conventions' },
        'Conventions: right-handed, +Y up (as three.js and OpenGL); q = x i + y j + z k + w, real part last; angles in degrees, the rotation vector in radians. ',
        'Type numbers or expressions such as √2/2, pi/4 or 45°.',
      ),
      status,
    );

    // ------------------------------------------------------------ the fields
    const fields: FieldUi[] = [];
    const fieldGrid = h('div', { class: 'pg-fields' });
    // The fields sit in the panel, beside the 3D view on a wide screen and under it on a phone, where
    // the view stays on screen (sticky, style.css) while they are edited: the model follows each
    // keystroke in view ("one rotation, every way of writing it").
    layout.panel.append(h('h2', { class: 'pg-heading' }, 'One rotation, every way of writing it'), fieldGrid);

    function messageFor(field: FieldUi, text: string, kind: 'error' | 'note' | ''): void {
      // Written only when it changes: this runs for every field on every drag move.
      setText(field.message, text);
      const className = `pg-message${kind ? ` pg-message--${kind}` : ''}`;
      if (field.message.className !== className) field.message.className = className;
      if (field.message.hidden !== (text === '')) field.message.hidden = text === '';
    }

    function markInvalid(field: FieldUi, invalid: readonly number[]): void {
      field.inputs.forEach((input, i) => {
        if (invalid.includes(i)) input.setAttribute('aria-invalid', 'true');
        else if (input.hasAttribute('aria-invalid')) input.removeAttribute('aria-invalid');
      });
      field.root.classList.toggle('pg-field--invalid', invalid.length > 0);
    }

    function setBoxes(field: FieldUi, values: readonly number[]): void {
      field.exact = [...values];
      field.shown = values.map((v) => formatNumber(v, state.digits));
      field.inputs.forEach((input, i) => {
        if (input.value !== field.shown[i]) input.value = field.shown[i]!;
      });
    }

    function makeInput(label: string, unit: string, fieldId: string, index: number, messageId: string, extraClass = ''): HTMLElement & { input: HTMLInputElement } {
      const id = `pg-${fieldId}-${index}-${++nextId}`;
      // A long unit goes into the label, so that narrow boxes keep their room for digits.
      if (unit.length > 1) {
        label = `${label} (${unit})`;
        unit = '';
      }
      const input = h('input', {
        id,
        type: 'text',
        class: 'pg-input',
        autocomplete: 'off',
        autocapitalize: 'off',
        spellcheck: 'false',
        'aria-describedby': messageId,
        'data-box': index,
      });
      const wrap = h('div', { class: `pg-box ${extraClass}`.trim() }, h('label', { for: id }, label), h('span', { class: 'pg-box-input' }, input, unit ? h('span', { class: 'pg-unit', 'aria-hidden': 'true' }, unit) : null));
      return Object.assign(wrap, { input });
    }

    function fieldCard(id: FieldId, title: string, persona: string): { card: HTMLElement; message: HTMLElement; messageId: string; body: HTMLElement } {
      const messageId = `pg-msg-${id}-${++nextId}`;
      const message = h('p', { class: 'pg-message', id: messageId, 'aria-live': 'polite', hidden: true });
      const body = h('div', { class: 'pg-field-body' });
      const card = h('fieldset', { class: 'pg-field', 'data-field': id }, h('legend', {}, title, ' ', h('span', { class: 'pg-persona' }, `(${persona})`)), body, message);
      fieldGrid.append(card);
      return { card, message, messageId, body };
    }

    // Quaternion, algebraic notation.
    {
      const { card, message, messageId, body } = fieldCard('algebraic', 'Quaternion', 'the slides\' notation');
      const box = makeInput('q = x i + y j + z k + w', '', 'algebraic', 0, messageId, 'pg-box--wide');
      body.append(box);
      let exactQ: Quaternion | null = null;
      const field: FieldUi = {
        id: 'algebraic',
        root: card,
        inputs: [box.input],
        message,
        exact: [],
        shown: [],
        read() {
          if (exactQ && box.input.value === field.shown[0]) return { ok: true, q: exactQ };
          return readAlgebraic(box.input.value);
        },
        render(q) {
          exactQ = q;
          field.shown = [formatAlgebraic(q, state.digits)];
          if (box.input.value !== field.shown[0]) box.input.value = field.shown[0]!;
        },
      };
      fields.push(field);
    }

    // The number-box fields.
    let eulerSeqSelect: HTMLSelectElement | null = null;
    let eulerBoxes: (HTMLElement & { input: HTMLInputElement })[] = [];
    let eulerDescription: HTMLElement | null = null;
    let gimbalNote: HTMLElement | null = null;
    let rotvecNote: HTMLElement | null = null;
    let rpyNote: HTMLElement | null = null;
    for (const def of NUMERIC_FIELDS) {
      const { card, message, messageId, body } = fieldCard(def.id, def.title, def.persona);
      const ctx = { seq: state.seq };
      const labels = def.labels(ctx);
      const units = def.units(ctx);
      const boxes = labels.map((label, i) => makeInput(label, units[i]!, def.id, i, messageId, def.id === 'matrix' ? `axis-${'xyz'[i % 3]}` : ''));
      if (def.id === 'matrix') {
        const head = h('div', { class: 'pg-matrix-head', 'aria-hidden': 'true' }, h('span', { class: 'axis-x' }, 'X axis'), h('span', { class: 'axis-y' }, 'Y axis'), h('span', { class: 'axis-z' }, 'Z axis'));
        body.append(head, h('div', { class: 'pg-matrix' }, ...boxes));
        body.append(h('p', { class: 'pg-hint' }, 'Rows as on paper. The columns are the local X, Y, Z axes drawn on the model (slide 66).'));
      } else if (def.id === 'euler') {
        const seqId = `pg-seq-${++nextId}`;
        eulerSeqSelect = h(
          'select',
          { id: seqId },
          h('optgroup', { label: 'Intrinsic (upper case)' }, ...EULER_SEQUENCES.filter((s) => s === s.toUpperCase()).map((s) => h('option', { value: s, selected: s === state.seq }, `${s}${isProperEuler(s) ? ' (proper)' : ''}`))),
          h('optgroup', { label: 'Extrinsic (lower case)' }, ...EULER_SEQUENCES.filter((s) => s !== s.toUpperCase()).map((s) => h('option', { value: s, selected: s === state.seq }, `${s}${isProperEuler(s) ? ' (proper)' : ''}`))),
        );
        eulerDescription = h('p', { class: 'pg-hint' });
        gimbalNote = h('div', { class: 'pg-gimbal', role: 'status', hidden: true });
        eulerBoxes = boxes;
        body.append(h('div', { class: 'demo-select' }, h('label', { for: seqId }, 'Sequence'), eulerSeqSelect), eulerDescription, h('div', { class: 'pg-row' }, ...boxes), gimbalNote);
      } else if (def.id === 'rpy') {
        rpyNote = h('div', { class: 'pg-gimbal', role: 'status', hidden: true });
        body.append(
          h('div', { class: 'pg-row' }, ...boxes),
          rpyNote,
          h(
            'p',
            { class: 'pg-hint' },
            'The pilot looks along −Z, right wing +X, up +Y. Yaw about +Y (positive: nose left), then pitch about the new +X (positive: nose up), then roll about the new +Z (positive: right wing up). ',
            'q = q_Y(yaw)·q_X(pitch)·q_Z(roll), the Euler sequence YXZ. (Aviation\'s Z-down frames count yaw and roll to the right as positive.)',
          ),
        );
      } else if (def.id === 'rotationVector') {
        rotvecNote = h('p', { class: 'pg-hint' });
        body.append(h('div', { class: 'pg-row' }, ...boxes), rotvecNote);
      } else {
        body.append(h('div', { class: 'pg-row' }, ...boxes));
      }
      const field: FieldUi = {
        id: def.id,
        root: card,
        inputs: boxes.map((b) => b.input),
        message,
        exact: [],
        shown: [],
        read() {
          const texts = field.inputs.map((i) => i.value);
          const exact = texts.map((t, i) => (t === field.shown[i] ? field.exact[i] : undefined));
          return readField(def, texts, { seq: state.seq }, exact);
        },
        render(q) {
          setBoxes(field, def.toValues(q, { seq: state.seq }));
        },
      };
      fields.push(field);
    }

    function fieldById(id: FieldId): FieldUi {
      return fields.find((f) => f.id === id)!;
    }

    eulerSeqSelect?.addEventListener('change', () => {
      state = { ...state, seq: eulerSeqSelect!.value as EulerSequence };
      changed = true;
      const labels = EULER_FIELD.labels({ seq: state.seq });
      eulerBoxes.forEach((b, i) => (b.querySelector('label')!.textContent = labels[i]!));
      const euler = fieldById('euler');
      markInvalid(euler, []);
      messageFor(euler, '', '');
      renderAll(null);
    });

    // Editing a field.
    for (const field of fields) {
      const onEdit = (): void => {
        const r = field.read();
        if (!r.ok) {
          markInvalid(field, r.invalid);
          messageFor(field, r.message, 'error');
          return;
        }
        markInvalid(field, []);
        messageFor(field, r.note ?? '', r.note ? 'note' : '');
        // The field keeps the text as typed (a student typing an axis box by box must not be overwritten,
        // and typed Euler angles at gimbal lock stay as chosen); its note says what was normalized.
        if (!r.q.equals(state.q, 0)) setRotation(r.q, field, '');
      };
      for (const input of field.inputs) {
        input.addEventListener('input', onEdit);
      }
    }

    // ------------------------------------------------------------ recap
    const recapBody = h('tbody');
    const recapSection = h(
      'section',
      { class: 'pg-recap', 'aria-labelledby': `pg-recap-h-${++nextId}` },
      h('h2', { id: `pg-recap-h-${nextId}`, class: 'pg-heading' }, 'The recap, measured (slides 62–63)'),
      h(
        'div',
        { class: 'pg-table-wrap', role: 'region', tabindex: 0, 'aria-label': 'Recap table (scrolls sideways on small screens)' },
        h(
          'table',
          { class: 'pg-recap-table', 'aria-describedby': `pg-recap-how-${nextId}` },
          h('caption', { class: 'visually-hidden' }, 'Storage and operation counts per representation, for the current rotation'),
          h('thead', {}, h('tr', {}, ...['Representation', 'Stores', 'This rotation', 'Apply to a point', 'Invert', 'Compose'].map((t) => h('th', { scope: 'col' }, t)))),
          recapBody,
        ),
      ),
      h(
        'p',
        { class: 'pg-hint', id: `pg-recap-how-${nextId}` },
        'Scalars stored, and arithmetic per operation: × products, ± sums, ÷ divisions, neg sign flips, √ square roots, trig sin/cos/atan2. ',
        'Counted by running each formula (the ones this site computes with; for Euler angles three elementary turns, and the product of three axis quaternions) with an arithmetic that tallies every operation and skips known zeros; ',
        'each counted formula gives the same numbers as the site\'s own. The counts are the same for every rotation: the formulas have no branches that change them (gimbal lock and tiny angles aside).',
      ),
    );
    root.append(recapSection);

    // The counts depend on the sequence only (recapRows runs every formula with a counting arithmetic,
    // ~5 ms): computed once per sequence.
    const recapCache = new Map<EulerSequence, ReturnType<typeof recapRows>>();
    function renderRecap(): void {
      let rows = recapCache.get(state.seq);
      if (!rows) recapCache.set(state.seq, (rows = recapRows(state.seq)));
      const d = state.digits;
      const n = (v: number): string => formatNumber(v, d);
      const q = state.q;
      const { axis, angle } = q.toAxisAngle();
      const rv = q.toRotationVector();
      const texts = [
        q.toMatrix3().toRows().flat().map(n).join(', '),
        q.toEuler(state.seq).angles.map((a) => n(a * DEG_PER_RAD)).join(', '),
        [axis.x, axis.y, axis.z, angle * DEG_PER_RAD].map(n).join(', '),
        [rv.x, rv.y, rv.z].map(n).join(', '),
        [q.x, q.y, q.z, q.w].map(n).join(', '),
      ];
      recapBody.replaceChildren(
        ...rows.map((r, i) =>
          h(
            'tr',
            {},
            h('th', { scope: 'row' }, r.name),
            h('td', {}, `${r.scalars} scalars = ${r.scalars * 4} bytes as float32`, h('br'), h('small', {}, r.storageNote)),
            h('td', {}, h('code', {}, texts[i]!), h('br'), h('small', {}, `${texts[i]!.length} characters as text`)),
            h('td', {}, formatCounts(r.apply), h('br'), h('small', {}, r.applyHow)),
            h('td', {}, formatCounts(r.invert), h('br'), h('small', {}, r.invertHow)),
            h('td', {}, formatCounts(r.compose), h('br'), h('small', {}, r.composeHow)),
          ),
        ),
      );
    }

    // ------------------------------------------------------------ engines
    const engineCards = h('div', { class: 'pg-engines-grid' });
    const pasteId = `pg-paste-${++nextId}`;
    const pasteAsId = `pg-paste-as-${nextId}`;
    const pasteMessageId = `pg-paste-msg-${nextId}`;
    const pasteArea = h('textarea', { id: pasteId, class: 'pg-paste', rows: 3, spellcheck: 'false', 'aria-describedby': pasteMessageId, placeholder: 'e.g. transform.rotation = Quaternion.Euler(0, -90, 0);' });
    const pasteAs = h(
      'select',
      { id: pasteAsId },
      h('option', { value: 'auto' }, 'Detect from the text'),
      ...ENGINE_IDS.map((id) => h('option', { value: id }, ENGINES[id].name)),
    );
    const pasteButton = h('button', { type: 'button', class: 'demo-button', title: 'Ctrl+Enter in the text box does the same' }, 'Read');
    const pasteMessage = h('p', { class: 'pg-message', id: pasteMessageId, 'aria-live': 'polite', hidden: true });
    pasteArea.addEventListener('keydown', (event) => {
      // Ctrl+Enter (⌘+Enter) reads, as in many code boxes; plain Enter makes a new line.
      if (event.key === 'Enter' && (event.ctrlKey || event.metaKey)) {
        event.preventDefault();
        pasteButton.click();
      }
    });
    pasteButton.addEventListener('click', () => {
      const r = readEngineText(pasteAs.value as EngineId | 'auto', pasteArea.value);
      if (!r.ok) {
        pasteArea.setAttribute('aria-invalid', 'true');
        pasteMessage.textContent = r.message;
        pasteMessage.className = 'pg-message pg-message--error';
        pasteMessage.hidden = false;
        return;
      }
      pasteArea.removeAttribute('aria-invalid');
      pasteMessage.textContent = `${r.read} Every field now shows it.`;
      pasteMessage.className = 'pg-message pg-message--note';
      pasteMessage.hidden = false;
      setRotation(r.q, null, '');
    });
    const pasteSection = h(
      'div',
      { class: 'pg-paste-box' },
      h('h3', {}, 'Paste from an engine'),
      h('label', { for: pasteId }, 'A line of code or printed output'),
      pasteArea,
      h('div', { class: 'pg-paste-row' }, h('div', { class: 'demo-select' }, h('label', { for: pasteAsId }, 'Read as'), pasteAs), pasteButton),
      pasteMessage,
    );
    const enginesBody = h(
      'div',
      {},
      h('p', { class: 'pg-hint' }, 'What each engine would store or print for this rotation, and the line of code that builds it, converted to its axes. Copy a line, or paste one back below.'),
      engineCards,
      pasteSection,
    );
    const enginesHeadingId = `pg-engines-h-${++nextId}`;
    const enginesSection = embedded
      ? h('details', { class: 'pg-engines' }, h('summary', {}, h('span', { id: enginesHeadingId }, 'Engine conventions: three.js, Unity, Unreal, OpenGL, glTF, Eigen/SciPy')), enginesBody)
      : h('section', { class: 'pg-engines', 'aria-labelledby': enginesHeadingId }, h('h2', { id: enginesHeadingId, class: 'pg-heading' }, 'Engine conventions (slides 72–74)'), enginesBody);
    root.append(enginesSection);

    function snippetRow(label: string, text: string, copyStatus: HTMLElement): HTMLElement {
      const copy = h('button', { type: 'button', class: 'demo-button pg-copy', 'aria-label': `Copy: ${label}` }, 'Copy');
      copy.addEventListener('click', () => void copyText(text, copyStatus, `Copied: ${label}.`));
      return h('div', { class: 'pg-snippet' }, h('div', { class: 'pg-snippet-label' }, label), h('div', { class: 'pg-snippet-line' }, h('pre', {}, h('code', {}, text)), copy));
    }

    function renderEngines(): void {
      engineCards.replaceChildren(
        ...ENGINE_IDS.map((id) => {
          const v = engineView(id, state.q, { digits: state.digits, seq: state.seq });
          const copyStatus = h('p', { class: 'pg-copy-status', role: 'status' });
          return h(
            'article',
            { class: 'pg-engine', 'data-engine': id },
            h('h3', {}, v.name),
            h('p', { class: 'pg-hint' }, v.convention),
            h('p', { class: 'pg-mapping' }, h('strong', {}, 'From this page: '), v.mapping),
            h('h4', {}, 'Stores / prints'),
            ...v.stores.map((s) => snippetRow(s.label, s.text, copyStatus)),
            h('h4', {}, 'Code'),
            ...v.code.map((s) => snippetRow(s.label, s.text, copyStatus)),
            v.note ? h('p', { class: 'pg-message pg-message--note' }, v.note) : null,
            copyStatus,
          );
        }),
      );
    }

    // ------------------------------------------------------------ state changes

    /** Makes q the rotation; every field but `source` (the one being typed in) shows it. */
    function setRotation(q: Quaternion, source: FieldUi | null, announce: string, options: { dragging?: boolean } = {}): void {
      state = { ...state, q };
      changed = true;
      renderAll(source, options.dragging ?? false);
      // A drag writes its words once, not on every move (each rewrite made the page relayout); a
      // button pressed twice says its words again.
      if (options.dragging) setText(status, announce);
      else status.textContent = announce;
    }

    // While the model is dragged, the fields and the model follow every move, but the recap table, the
    // engine cards and the address (hundreds of nodes, and a history call) wait until the drag pauses:
    // rebuilding them per pointer move cost ~15 ms a frame, and Chromium throttles frequent replaceState.
    let heavyTimer: ReturnType<typeof setTimeout> | undefined;
    function renderHeavy(): void {
      heavyTimer = undefined;
      flushFields(); // in case no frame came (a hidden tab): the fields, recap and engines agree
      renderRecap();
      renderEngines();
      const hash = stateHash(state);
      shareLink.setAttribute('href', hash);
      // On its own page the address follows the state once it changes, without a history entry per keystroke.
      if (!embedded && changed && location.hash.startsWith('#/demo/playground') && location.hash !== hash) {
        history.replaceState(history.state, '', hash);
      }
    }

    // While dragging, the fields are written at the end of the 3D view's frame (stage.afterDraw), after
    // the frame has read the view sizes: written in the pointer handler, they made that read lay the
    // whole page out inside the frame's script (~3 ms: thirty text boxes change). Every move still
    // updates every field, one frame later at most; the latest rotation wins when moves come faster.
    let fieldsPending = false;
    function flushFields(): void {
      if (!fieldsPending) return;
      fieldsPending = false;
      renderFields(null);
    }

    function renderFields(source: FieldUi | null): void {
      for (const field of fields) {
        if (field === source) continue;
        field.render(state.q);
        markInvalid(field, []);
        messageFor(field, '', '');
      }
      renderGimbal(source);
      const rv = state.q.toRotationVector();
      if (rotvecNote) setText(rotvecNote, `Length |v| = θ = ${formatNumber(rv.length(), state.digits)} rad = ${formatNumber(rv.length() * DEG_PER_RAD, 2)}°; direction = the axis.`);
      if (eulerDescription) setText(eulerDescription, describeSequence(state.seq));
      guide.update(state.q);
    }

    function renderAll(source: FieldUi | null, dragging = false): void {
      if (dragging && view) {
        if (!fieldsPending) {
          fieldsPending = true;
          view.stage.afterDraw(flushFields);
        }
      } else {
        // A typed edit or a button: everything now (a drag move still waiting is superseded).
        fieldsPending = false;
        renderFields(source);
      }
      view?.show(state.q);
      if (heavyTimer !== undefined) clearTimeout(heavyTimer);
      if (dragging) heavyTimer = setTimeout(renderHeavy, 150);
      else renderHeavy();
    }

    function renderGimbal(source: FieldUi | null): void {
      if (!gimbalNote) return;
      const family = gimbalFamily(state.q, state.seq);
      const rpyFamily = gimbalFamily(state.q, 'YXZ');
      const lines: string[] = [];
      if (family) {
        const [a, b, c] = family.chosen.map((v) => formatNumber(v, 2));
        const letters = state.seq.toUpperCase();
        const combo = family.fixed === 'sum' ? `${letters[0]} + ${letters[2]}` : `${letters[0]} − ${letters[2]}`;
        const others = family.others.map((m) => `(${m.map((v) => formatNumber(v, 2)).join('°, ')}°)`).join(' and ');
        lines.push(
          `Gimbal lock: the middle angle is ${b}°, so the first and third turns are about the same line. A whole family of angles gives this rotation: ` +
            `every triple with ${b}° in the middle and first ${family.fixed === 'sum' ? '+' : '−'} third = ${formatNumber(family.valueDeg, 2)}° (${combo}), e.g. ${others}. ` +
            `toEuler chose (${a}°, ${b}°, ${c}°): the third angle 0, the whole turn on the first.`,
        );
        if (source?.id === 'euler') {
          const typed = source.inputs.map((i) => i.value).join('°, ');
          lines.push(`You typed (${typed}°): also a member of the family.`);
        }
      }
      setText(gimbalNote, lines.join(' '));
      if (gimbalNote.hidden !== (lines.length === 0)) gimbalNote.hidden = lines.length === 0;
      if (rpyNote) {
        setText(
          rpyNote,
          rpyFamily
            ? `Gimbal lock (pitch ${formatNumber(rpyFamily.chosen[1], 2)}°): yaw and roll turn about the same line, so only yaw ${rpyFamily.fixed === 'sum' ? '+' : '−'} roll = ${formatNumber(rpyFamily.valueDeg, 2)}° is fixed; roll 0 was chosen.`
            : '',
        );
        if (rpyNote.hidden !== !rpyFamily) rpyNote.hidden = !rpyFamily;
      }
      fieldById('euler').root.classList.toggle('pg-field--locked', family !== null);
      fieldById('rpy').root.classList.toggle('pg-field--locked', rpyFamily !== null);
    }

    renderAll(null);
    ctx.onDispose(() => {
      if (heavyTimer !== undefined) clearTimeout(heavyTimer);
      view?.dispose();
      view = null;
    });
  },
});

/** Copies text with the async clipboard API; says so, or says how to copy by hand when it fails. */
async function copyText(text: string, status: HTMLElement, done: string): Promise<void> {
  try {
    if (!navigator.clipboard?.writeText) throw new Error('no clipboard API');
    await navigator.clipboard.writeText(text);
    status.textContent = done;
    status.classList.remove('pg-copy-status--error');
  } catch {
    status.textContent = 'Could not copy: this browser did not allow clipboard access here. Select the text and press Ctrl+C (⌘C on a Mac).';
    status.classList.add('pg-copy-status--error');
  }
}

