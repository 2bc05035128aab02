/**
 * Finding and driving a mounted exercise widget's parts in happy-dom, by what a student sees: the
 * field's label, the button's text, the status line.
 */

/** The field whose <label for> text matches `name`. */
export function fieldByName(host: ParentNode, name: RegExp): HTMLInputElement | HTMLTextAreaElement {
  for (const label of host.querySelectorAll('label[for]')) {
    if (name.test(label.textContent ?? '')) return host.querySelector(`#${CSS.escape(label.getAttribute('for')!)}`)!;
  }
  throw new Error(`no field named ${name}`);
}

/** The button whose text is `name` (or matches it). */
export function buttonByName(host: ParentNode, name: string | RegExp): HTMLButtonElement {
  const b = [...host.querySelectorAll('button')].find((x) => (typeof name === 'string' ? x.textContent === name : name.test(x.textContent ?? '')));
  if (!b) throw new Error(`no button ${name}`);
  return b;
}

/** Types `text` into a field as a student would: the value changes and an input event follows. */
export function typeInto(field: HTMLInputElement | HTMLTextAreaElement, text: string): void {
  field.value = text;
  field.dispatchEvent(new Event('input', { bubbles: true }));
}

/** Checks the radio button or checkbox whose label matches `name`. */
export function choose(host: ParentNode, name: RegExp): void {
  const input = fieldByName(host, name) as HTMLInputElement;
  if (input.type !== 'radio' && input.type !== 'checkbox') throw new Error(`${name} is a ${input.type}, not a choice`);
  input.checked = true;
  input.dispatchEvent(new Event('change', { bubbles: true }));
}

/** The verdict line's text. */
export const statusText = (host: ParentNode): string => host.querySelector('[role="status"].exercise-status')!.textContent ?? '';
/** The attempts line's text. */
export const attemptsText = (host: ParentNode): string => host.querySelector('.exercise-attempts')!.textContent ?? '';
