/**
 * Shared by the demos' happy-dom mount tests: mount a demo into the document (disposed after each
 * test) and move a labelled slider as a student would.
 */
import { afterEach } from 'vitest';
import type { DemoHandle, MountDemo } from '../../../src/demos/types';

let handle: DemoHandle | null = null;
afterEach(() => {
  handle?.dispose();
  handle = null;
  document.body.replaceChildren();
});

/** Mounts `mount` full size with `state` in a fresh host element; the handle is disposed after the test. */
export async function mountIn(mount: MountDemo, state: Record<string, string> = {}): Promise<HTMLElement> {
  const host = document.createElement('div');
  document.body.append(host);
  handle = await mount(host, { embedded: false, state });
  return host;
}

/** Sets the range input whose label text is `label` and fires its input event. */
export function setRange(host: HTMLElement, label: string, value: number): void {
  const input = [...host.querySelectorAll('label')].find((l) => l.textContent === label)!.control as HTMLInputElement;
  input.value = String(value);
  input.dispatchEvent(new Event('input'));
}

/** Disposes the demo mounted by `mountIn` now (to test what dispose leaves behind). */
export function disposeMounted(): void {
  handle?.dispose();
  handle = null;
}
