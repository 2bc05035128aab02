/**
 * Labelled controls for the demos. Native `<input type="range">`, `<button>`, `<select>` and
 * checkboxes: they work with mouse, touch and keyboard (arrows, Page Up/Down, Home/End) and screen
 * readers for free. Every slider shows its label and its value with the unit next to it.
 */
import { formatFixed } from '../notation/print';
import { h } from '../ui/dom';

let nextId = 0;
const uid = (prefix: string): string => `${prefix}-${++nextId}`;

/** A labelled slider. */
export interface Slider {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /** Current value (a number in the slider's unit). */
  readonly value: number;
  /** Sets the value without calling `onInput` (e.g. when a button moves the state). */
  set(value: number): void;
}

/** Options of `slider`. */
export interface SliderOptions {
  /** Visible label, e.g. "Angle α" (the unit is added to the value, not the label). */
  readonly label: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly value: number;
  /** Unit shown after the value: '°' for degrees (default), '' for none. */
  readonly unit?: string;
  /** Digits after the decimal point in the shown value (default 0). */
  readonly digits?: number;
  /** Words for screen readers (default: "degrees" when the unit is °). */
  readonly unitWords?: string;
  /** Extra class on the wrapper, e.g. an axis colour class. */
  readonly className?: string;
  /** Called on every change with the new value. */
  readonly onInput: (value: number) => void;
}

/** Creates a labelled slider with a live value display. */
export function slider(options: SliderOptions): Slider {
  const id = uid('slider');
  const unit = options.unit ?? '°';
  const words = options.unitWords ?? (unit === '°' ? 'degrees' : unit);
  const digits = options.digits ?? 0;
  const input = h('input', {
    type: 'range',
    id,
    min: options.min,
    max: options.max,
    step: options.step,
    value: options.value,
  });
  // A plain span, not <output>: <output> is a live region, and aria-valuetext already speaks the value.
  const output = h('span', { class: 'demo-slider-value', 'aria-hidden': 'true' });
  const show = (value: number): void => {
    const text = formatNumber(value, digits);
    output.textContent = `${text}${unit}`;
    input.setAttribute('aria-valuetext', words ? `${text} ${words}` : text);
  };
  show(options.value);
  input.addEventListener('input', () => {
    const value = Number(input.value);
    show(value);
    options.onInput(value);
  });
  const element = h(
    'div',
    { class: `demo-slider ${options.className ?? ''}`.trim() },
    h('label', { for: id }, options.label),
    output,
    input,
  );
  return {
    element,
    input,
    get value() {
      return Number(input.value);
    },
    set(value) {
      input.value = String(value);
      show(Number(input.value));
    },
  };
}

/** A slider for a parameter from 0 to 1 (e.g. the interpolation t) in steps of 0.01, shown with two decimals, no unit. */
export function parameterSlider(label: string, value: number, onInput: (value: number) => void): Slider {
  return slider({ label, min: 0, max: 1, step: 0.01, value, unit: '', digits: 2, unitWords: '', onInput });
}

/** A button with visible text. */
export function button(label: string, onClick: () => void, attrs: Record<string, string> = {}): HTMLButtonElement {
  const el = h('button', { type: 'button', class: 'demo-button', ...attrs }, label);
  el.addEventListener('click', onClick);
  return el;
}

/** A labelled checkbox (a toggle). */
export function checkbox(label: string, checked: boolean, onChange: (checked: boolean) => void): { element: HTMLElement; input: HTMLInputElement } {
  const input = h('input', { type: 'checkbox', checked });
  input.addEventListener('change', () => onChange(input.checked));
  return { element: h('label', { class: 'demo-check' }, input, ' ', label), input };
}

/** A labelled drop-down list. */
export function select<T extends string>(
  label: string,
  choices: readonly { value: T; label: string }[],
  value: T,
  onChange: (value: T) => void,
): { element: HTMLElement; input: HTMLSelectElement } {
  const id = uid('select');
  const input = h('select', { id }, ...choices.map((c) => h('option', { value: c.value, selected: c.value === value }, c.label)));
  input.addEventListener('change', () => onChange(input.value as T));
  return { element: h('div', { class: 'demo-select' }, h('label', { for: id }, label), input), input };
}

/** The readouts' and sliders' numbers: fixed digits, −0 as 0, a true minus sign (src/notation's `formatFixed`). */
export const formatNumber = formatFixed;

/** Buttons that set a value to each of `values`: text "360°", accessible name "Go to α = 360°". */
export function jumpButtons(name: string, values: readonly number[], onJump: (value: number) => void, unit = '°'): HTMLButtonElement[] {
  return values.map((v) => button(`${v}${unit}`, () => onJump(v), { 'aria-label': `Go to ${name} = ${v}${unit}` }));
}

/** A drop-down list of named presets (`{ name: { label } }`), in the order of the record. */
export function presetSelect<T extends string>(
  label: string,
  presets: Readonly<Record<T, { readonly label: string }>>,
  value: T,
  onChange: (value: T) => void,
): { element: HTMLElement; input: HTMLSelectElement } {
  return select<T>(label, (Object.keys(presets) as T[]).map((k) => ({ value: k, label: presets[k].label })), value, onChange);
}
