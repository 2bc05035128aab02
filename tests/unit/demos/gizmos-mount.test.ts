// @vitest-environment happy-dom
/**
 * The three demos mount and work without WebGL (happy-dom has none): the stage says so in words, the
 * readouts and controls keep working, and dispose() removes everything.
 */
import { afterEach, describe, expect, test } from 'vitest';
import { mount as mountGizmos } from '../../../src/demos/gizmos';
import type { DemoHandle, MountDemo } from '../../../src/demos/types';

let handle: DemoHandle | null = null;
afterEach(() => {
  handle?.dispose();
  handle = null;
  document.body.replaceChildren();
});

async function mountIn(mount: MountDemo, state: Record<string, string> = {}): Promise<HTMLElement> {
  const host = document.createElement('div');
  document.body.append(host);
  handle = await mount(host, { embedded: false, state });
  return host;
}

function setRange(host: HTMLElement, label: string, value: number): void {
  const input = [...host.querySelectorAll('label')].find((l) => l.textContent === label)!.control as HTMLInputElement;
  input.value = String(value);
  input.dispatchEvent(new Event('input'));
}

describe('gizmos without WebGL', () => {
  test('the nudge buttons change the quaternion readout', async () => {
    const host = await mountIn(mountGizmos);
    const button = host.querySelector<HTMLButtonElement>('button[aria-label="Turn +15° about Y"]')!;
    button.click();
    expect(host.querySelector('.demo-readouts')!.textContent).toContain('0.1305');
  });
});

