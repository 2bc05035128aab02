import { h } from './dom';

/**
 * A usage hint in two wordings, one for a mouse and keyboard ("hover", keys) and one for a touch
 * screen ("tap"); styles.css shows the one that fits the device (`hover: none` and a coarse pointer).
 */
export function deviceHint(pointer: string, touch: string): HTMLElement {
  return h('span', { class: 'device-hint' }, h('span', { class: 'hint-pointer' }, pointer), h('span', { class: 'hint-touch' }, touch));
}
