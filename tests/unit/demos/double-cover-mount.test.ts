// @vitest-environment happy-dom
/**
 * The three demos mount and work without WebGL (happy-dom has none): the stage says so in words, the
 * readouts and controls keep working, and dispose() removes everything.
 */
import { afterEach, describe, expect, test } from 'vitest';
import { mount as mountDoubleCover } from '../../../src/demos/double-cover';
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

describe('double-cover without WebGL', () => {
  test('says there is no WebGL, and the readout still reports q = −q₀ at 360°', async () => {
    const host = await mountIn(mountDoubleCover, { alpha: '360' });
    expect(host.textContent).toContain('needs WebGL');
    expect(host.querySelector('[data-testid="cover-status"]')!.textContent).toMatch(/^q = −q₀/);
    setRange(host, 'Turn α', 720);
    expect(host.querySelector('[data-testid="cover-status"]')!.textContent).toMatch(/^q = q₀: after two full turns/);
  });

  test('a link value it cannot read is ignored and said so', async () => {
    const host = await mountIn(mountDoubleCover, { alpha: 'lots', axis: 'w' });
    const text = host.querySelector('.demo-description')!.textContent!;
    expect(text).toContain('alpha=lots was ignored');
    expect(text).toContain('axis=w was ignored');
  });

  test('dispose removes the demo from the page', async () => {
    const host = await mountIn(mountDoubleCover);
    handle!.dispose();
    handle = null;
    expect(host.children).toHaveLength(0);
  });
});

