// @vitest-environment happy-dom
/** The hypersphere demo mounts and works without WebGL: it says so, the readouts and controls keep working. */
import { describe, expect, test } from 'vitest';
import { mount } from '../../../../src/demos/hypersphere/view';
import { disposeMounted, mountIn, setRange } from '../mount-helpers';

const status = (host: HTMLElement): string => host.querySelector('[data-testid="hypersphere-status"]')!.textContent!;

describe('hypersphere without WebGL', () => {
  test('says there is no WebGL; the angle slider still moves q to −q₀ at 360°', async () => {
    const host = await mountIn(mount);
    expect(host.textContent).toContain('needs WebGL');
    expect(status(host)).toMatch(/^q ≠ ±q₀/);
    setRange(host, 'Turn α', 360);
    expect(status(host)).toMatch(/^q = −q₀ = −1/);
    expect(host.querySelector('.hypersphere-q')!.textContent).toContain('−1');
    expect(host.querySelector('.demo-description')!.textContent).toContain('q = −q₀ = −1');
  });

  test('keys=none hides the interpolation readouts', async () => {
    const host = await mountIn(mount, { keys: 'none' });
    expect((host.querySelector('.hypersphere-interpolation') as HTMLElement).hidden).toBe(true);
  });

  test('a link value it cannot read is ignored and said so; dispose removes the demo', async () => {
    const host = await mountIn(mount, { angle: 'lots' });
    expect(host.querySelector('[role="note"]')!.textContent).toMatch(/^Ignored in the link: angle="lots"/);
    disposeMounted();
    expect(host.children).toHaveLength(0);
  });
});
