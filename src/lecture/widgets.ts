/**
 * The lecture's own small interactive parts, placed in slide Markdown by custom elements (like Mathigon's
 * markers): `<quaternion-product-table mode="units|terms|groups">` (slides 50–52), `<lecture-steps>`
 * (a step-by-step reveal of the ordered list inside it, slide 52) and `<quaternion-calculator>`
 * (slide 52; its code and the math module load only when it appears).
 * Light module: no three.js, no KaTeX JavaScript.
 */
import { h } from '../ui/dom';
import { deviceHint } from '../ui/hints';
import {
  COLUMN_COEFFICIENTS,
  ROW_COEFFICIENTS,
  TERM_GROUP_LABELS,
  TERM_GROUP_REASONS,
  UNITS,
  productTerm,
  signedUnitText,
  unitProduct,
  unitProductReason,
  type TermGroup,
  type Unit,
} from './product-table';

let uid = 0;
const nextId = (prefix: string) => `${prefix}-${++uid}`;

/** A unit as italic math text (the real 1 stays upright). */
function unitNode(text: string): Node {
  const negative = text.startsWith('\u2212');
  const bare = negative ? text.slice(1) : text;
  const frag = document.createDocumentFragment();
  if (negative) frag.append('\u2212');
  frag.append(bare === '1' ? '1' : h('var', {}, bare));
  return frag;
}

/** `<quaternion-product-table>`: hover or focus a cell to see its product and why (slides 50–52). */
class QuaternionProductTable extends HTMLElement {
  private built = false;

  connectedCallback(): void {
    if (this.built) return;
    this.built = true;
    const mode = this.getAttribute('mode') ?? 'units';
    if (mode === 'units') this.buildUnits();
    else this.buildTerms(mode === 'groups');
  }

  /** The detail panel under the table, read politely by screen readers when it changes. */
  private detailPanel(hint: HTMLElement): { panel: HTMLElement; show(title: Node | string, why: string): void } {
    const title = h('p', { class: 'pt-detail-title hint' }, hint);
    const why = h('p', { class: 'pt-detail-why' });
    const panel = h('div', { class: 'pt-detail', 'aria-live': 'polite', id: nextId('pt-detail') }, title, why);
    return {
      panel,
      show(t, w) {
        title.classList.toggle('hint', t === '');
        title.replaceChildren(t === '' ? hint.cloneNode(true) : t);
        why.textContent = w;
      },
    };
  }

  private buildUnits(): void {
    const detail = this.detailPanel(deviceHint('Hover or focus a cell: row × column.', 'Tap a cell: row × column.'));
    const head = h('tr', {}, h('th', { scope: 'col' }, h('span', { class: 'visually-hidden' }, 'row times column'), '×'), ...UNITS.map((u) => h('th', { scope: 'col' }, unitNode(u))));
    const rows = UNITS.map((a) =>
      h(
        'tr',
        {},
        h('th', { scope: 'row' }, unitNode(a)),
        ...UNITS.map((b) => {
          const p = unitProduct(a, b);
          const result = signedUnitText(p);
          const label = `${a}·${b} = ${result}`;
          const button = h('button', { type: 'button', class: 'pt-cell', 'aria-label': label, 'aria-describedby': detail.panel.id, 'data-product': label }, unitNode(result));
          const show = () => {
            this.querySelectorAll('.pt-cell.active').forEach((c) => c.classList.remove('active'));
            button.classList.add('active');
            detail.show(productLine(a, b, result), unitProductReason(a, b));
          };
          button.addEventListener('mouseenter', show);
          button.addEventListener('focus', show);
          button.addEventListener('click', show);
          return h('td', { class: p.sign < 0 ? 'neg' : p.unit === '1' ? 'real' : 'pos' }, button);
        }),
      ),
    );
    const caption = 'Products of the units: row (left factor) · column (right factor)';
    const table = h('table', { class: 'product-table units' }, h('caption', { class: 'visually-hidden' }, caption), h('thead', {}, head), h('tbody', {}, ...rows));
    arrowKeysMoveBetweenCells(table);
    this.replaceChildren(h('p', { class: 'pt-caption', 'aria-hidden': 'true' }, caption), h('div', { class: 'table-scroll', role: 'region', 'aria-label': 'Product table of i, j, k, 1', tabindex: '0' }, table), detail.panel);
  }

  private buildTerms(groups: boolean): void {
    const detail = this.detailPanel(
      groups
        ? deviceHint('Pick a group to see where its terms come from, or hover a cell.', 'Pick a group to see where its terms come from, or tap a cell.')
        : deviceHint('Hover or focus a cell to see how the term is computed.', 'Tap a cell to see how the term is computed.'),
    );
    const colHead = (c: number) => (UNITS[c] === '1' ? COLUMN_COEFFICIENTS[c] : `${COLUMN_COEFFICIENTS[c]} ${UNITS[c]}`);
    const rowHead = (r: number) => (UNITS[r] === '1' ? ROW_COEFFICIENTS[r] : `${ROW_COEFFICIENTS[r]} ${UNITS[r]}`);
    const cells: { td: HTMLElement; group: TermGroup }[] = [];
    const head = h(
      'tr',
      {},
      h('th', { scope: 'col' }, h('span', { class: 'visually-hidden' }, 'left factor w⃗, h (rows) times right factor v⃗, d (columns)'), '×'),
      ...UNITS.map((_, c) => h('th', { scope: 'col' }, termText(colHead(c)))),
    );
    const rows = UNITS.map((_, r) =>
      h(
        'tr',
        {},
        h('th', { scope: 'row' }, termText(rowHead(r))),
        ...UNITS.map((__, c) => {
          const term = productTerm(r, c);
          const button = h('button', { type: 'button', class: 'pt-cell', 'aria-label': `${term.derivation}; part ${TERM_GROUP_LABELS[term.group]}`, 'aria-describedby': detail.panel.id }, termText(term.text));
          const td = h('td', { class: `group-${term.group}`, 'data-group': term.group }, button);
          cells.push({ td, group: term.group });
          const show = () => {
            this.querySelectorAll('.pt-cell.active').forEach((x) => x.classList.remove('active'));
            button.classList.add('active');
            detail.show(
              term.derivation,
              `${term.rowUnit === '1' || term.columnUnit === '1' ? '' : `${term.rowUnit}·${term.columnUnit} = ${signedUnitText(term.result)}; `}reals commute with everything, so the coefficients move to the front. This term is part of ${TERM_GROUP_LABELS[term.group]}.`,
            );
          };
          button.addEventListener('mouseenter', show);
          button.addEventListener('focus', show);
          button.addEventListener('click', show);
          return td;
        }),
      ),
    );
    const table = h(
      'table',
      { class: `product-table terms${groups ? ' grouped' : ''}` },
      h('caption', { class: 'visually-hidden' }, '(e i + f j + g k + h) · (a i + b j + c k + d), term by term'),
      h('thead', {}, head),
      h('tbody', {}, ...rows),
    );
    arrowKeysMoveBetweenCells(table);
    const parts: Node[] = [h('p', { class: 'pt-caption', 'aria-hidden': 'true' }, '(e i + f j + g k + h) · (a i + b j + c k + d), term by term: rows are the left factor, columns the right one'), h('div', { class: 'table-scroll', role: 'region', 'aria-label': 'The sixteen terms of the product', tabindex: '0' }, table)];
    if (groups) {
      const order: TermGroup[] = ['wd', 'vh', 'cross', 'hd', 'dot'];
      const buttons = order.map((g) => {
        const b = h('button', { type: 'button', class: `pt-group group-${g}`, 'aria-pressed': 'false' }, TERM_GROUP_LABELS[g]);
        b.addEventListener('click', () => {
          const on = b.getAttribute('aria-pressed') !== 'true';
          buttons.forEach((x) => x.setAttribute('aria-pressed', 'false'));
          b.setAttribute('aria-pressed', String(on));
          table.classList.toggle('focus-group', on);
          for (const cell of cells) cell.td.classList.toggle('in-group', on && cell.group === g);
          detail.show(on ? `${TERM_GROUP_LABELS[g]}: ${cells.filter((x) => x.group === g).length} terms` : '', on ? TERM_GROUP_REASONS[g] : '');
        });
        return b;
      });
      parts.push(h('div', { class: 'pt-groups', role: 'group', 'aria-label': 'Highlight the terms of one part of the result' }, h('span', {}, 'Highlight: '), ...buttons));
    }
    parts.push(detail.panel);
    this.replaceChildren(...parts);
  }
}

/**
 * Arrow keys move between the cells of a product table, as in a spreadsheet (the deck leaves arrow keys
 * inside a table to the table; Tab still leaves it).
 */
function arrowKeysMoveBetweenCells(table: HTMLTableElement): void {
  table.addEventListener('keydown', (event) => {
    const moves: Record<string, [number, number]> = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowUp: [-1, 0], ArrowDown: [1, 0] };
    const move = moves[event.key];
    const cell = (event.target as Element).closest('td');
    if (!move || !cell) return;
    const rows = [...table.querySelectorAll<HTMLTableRowElement>(':scope > tbody > tr')];
    const r = rows.indexOf(cell.parentElement as HTMLTableRowElement);
    const cells = (row: HTMLTableRowElement) => [...row.querySelectorAll<HTMLTableCellElement>(':scope > td')];
    const c = cells(rows[r]).indexOf(cell as HTMLTableCellElement);
    const target = rows[r + move[0]] && cells(rows[r + move[0]])[c + move[1]];
    event.preventDefault();
    target?.querySelector('button')?.focus();
  });
}

/** `a·b = r` with italic units. */
function productLine(a: Unit, b: Unit, result: string): Node {
  return h('span', { class: 'pt-formula' }, unitNode(a), '·', unitNode(b), ' = ', unitNode(result));
}

/** A term such as `−be k`: letters in italics, as in the slides' math. */
function termText(text: string): Node {
  const span = h('span', { class: 'pt-term' });
  for (const piece of text.split(/(\s+)/)) {
    if (/^\s+$/.test(piece)) span.append('\u2009');
    else if (piece.startsWith('\u2212')) span.append('\u2212', h('var', {}, piece.slice(1)));
    else span.append(h('var', {}, piece));
  }
  return span;
}

/**
 * `<lecture-steps>`: shows the ordered list inside it one step at a time, with Previous / Next / Show all.
 * Without JavaScript and in print every step is visible (the list is ordinary content).
 */
class LectureSteps extends HTMLElement {
  private index = 0;
  private controls?: HTMLElement;

  connectedCallback(): void {
    if (this.controls || document.documentElement.classList.contains('deck-printing')) return;
    const items = () => [...this.querySelectorAll<HTMLElement>(':scope > ol > li')];
    if (items().length < 2) return;
    const status = h('span', { class: 'steps-status', 'aria-live': 'polite' });
    const prev = h('button', { type: 'button' }, '← Previous step');
    const next = h('button', { type: 'button', class: 'primary' }, 'Next step →');
    const all = h('button', { type: 'button' }, 'Show all');
    const render = () => {
      const list = items();
      list.forEach((li, i) => {
        li.hidden = i > this.index;
        li.classList.toggle('step-current', i === this.index && this.index < list.length - 1);
      });
      status.textContent = `Step ${this.index + 1} of ${list.length}`;
      prev.disabled = this.index === 0;
      next.disabled = all.disabled = this.index >= list.length - 1;
    };
    prev.addEventListener('click', () => {
      this.index = Math.max(0, this.index - 1);
      render();
    });
    next.addEventListener('click', () => {
      this.index = Math.min(items().length - 1, this.index + 1);
      render();
    });
    all.addEventListener('click', () => {
      this.index = items().length - 1;
      render();
    });
    this.controls = h('div', { class: 'steps-controls', role: 'group', 'aria-label': 'Derivation steps' }, prev, next, all, status);
    this.append(this.controls);
    render();
  }
}

/** `<quaternion-calculator>`: placeholder form until its module (with src/math) has loaded. */
class QuaternionCalculatorElement extends HTMLElement {
  private started = false;
  connectedCallback(): void {
    if (this.started) return;
    this.started = true;
    this.replaceChildren(h('p', { class: 'loading' }, 'Loading the calculator…'));
    import('./quaternion-calculator')
      .then((m) => m.buildCalculator(this))
      .catch((error: unknown) => {
        this.replaceChildren(h('p', { role: 'alert' }, 'The calculator could not be loaded. Reload the page to try again.'));
        console.warn('quaternion calculator failed to load', error);
      });
  }
}

/** Defines the lecture's custom elements once (safe to import twice). */
export function defineLectureWidgets(): void {
  if (!customElements.get('quaternion-product-table')) customElements.define('quaternion-product-table', QuaternionProductTable);
  if (!customElements.get('lecture-steps')) customElements.define('lecture-steps', LectureSteps);
  if (!customElements.get('quaternion-calculator')) customElements.define('quaternion-calculator', QuaternionCalculatorElement);
}
